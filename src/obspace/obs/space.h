// ObservationSpace: an ordered set of named channels (+ N-step history) over
// one task model, with a layout that names every offset.
//
// Built once per (task, spec) and shared const; the per-env dynamic part is an
// ObsRuntime plus the env's observation buffer, which also holds the history:
//   [o_t | o_{t-1} | ... | o_{t-N+1} | a_{t-1} | ... | a_{t-N+1}]
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "obspace/obs/channel.h"
#include "obspace/sim/default_observation.h"

namespace YAML {
class Node;
}

namespace obspace {

class TaskModel;

// One requested channel with its options.
struct ChannelRequest {
  std::string name;
  ChannelOptions options;
  bool from_preset = false;  // expanded from a preset: dropped silently where it has no dims
  bool operator==(const ChannelRequest&) const = default;
};

// The longest history (frames) a space may stack, everywhere: @hN, the
// `history` key of a space, --history and the train config.
inline constexpr int kMaxHistory = 64;

// What a user asks for: channels in order, and the history length.
struct SpaceSpec {
  std::string name = "custom";          // preset name or "custom", for display and storage
  std::vector<ChannelRequest> channels;  // in observation order
  int history = 1;                       // N in [1, kMaxHistory] (the paper uses N = 2)
  // "@realistic": when built on a task, the hardware channels without a
  // corruption of their own get the realistic one (docs/observations.md).
  bool realistic = false;

  // Canonical text: "q_jt,q_jt_dot,noise(dim=3)@h2" - round-trips through ParseSpaceSpec.
  std::string ToString() const;
  bool Has(std::string_view channel) const;
  // The spec ToString's text parses to: the channels of the preset that
  // ToString names are marked from_preset (dropped where a task lacks them),
  // the others not; `name` is that preset's when the text is just the preset
  // (with any @hN), else "custom". A training run builds this form, so the
  // space it trains is the one its record names.
  SpaceSpec Canonical() const;
  bool operator==(const SpaceSpec&) const = default;
};

// A named preset of the paper.
struct Preset {
  const char* name;         // e.g. "ours+x"
  const char* description;  // one line
  std::vector<const char*> channels;
};
std::span<const Preset> Presets();

// A task's own presets (DefaultObservationSource::TaskPresets).
using TaskPresetList = std::vector<NamedChannels>;

// Parses "ours+x", "q_jt,q_jt_dot,z", "rs,contact", "noise(dim=3)" and an
// optional "@hN" history suffix. Throws std::invalid_argument naming the bad
// item and listing the presets and channels. With `task_presets`, preset
// names are read as that task defines them (ObservationSpace::Build does
// this for a task with its own presets).
SpaceSpec ParseSpaceSpec(std::string_view text, const TaskPresetList* task_presets = nullptr);

// Parses a YAML space: a string (as ParseSpaceSpec), or a map with optional
// `preset`, `channels` (names or {name, dim, contact_threshold}), `add`,
// `remove` and `history`.
SpaceSpec SpaceSpecFromYaml(const YAML::Node& node);
SpaceSpec LoadSpaceSpecFile(const std::string& path);

// One contiguous block of the observation vector.
struct ChannelSlice {
  std::string channel;              // channel name, or "action_history"
  int lag = 0;                      // 0 = o_t, 1 = o_{t-1}, ...; action history: a_{t-lag}
  int offset = 0;
  int size = 0;
  std::vector<std::string> labels;  // per dimension; lagged copies end in "@t-<lag>"
  const ChannelDef* def = nullptr;  // null for the action history
  ChannelOptions options;
};

class ObservationSpace {
 public:
  // Resolves the spec on a task model (defined in env/space_on_task.cc: obs/
  // includes nothing of tasks/). Throws std::invalid_argument for unknown
  // channels (listing the valid ones for the task), duplicates, a channel with
  // no dimensions on this model, or a bad history length.
  static std::shared_ptr<const ObservationSpace> Build(const TaskModel& task, const SpaceSpec& spec);
  // Same over a bare model (no task: the OAI channel is unavailable).
  static std::shared_ptr<const ObservationSpace> Build(const mjModel& m, const DefaultObservationSource* task,
                                                       const SpaceSpec& spec);

  int dim() const { return dim_; }
  int base_dim() const { return base_dim_; }
  int history() const { return spec_.history; }
  const SpaceSpec& spec() const { return spec_; }
  const ObsModelInfo& info() const { return info_; }
  // Base channels (lag 0) first in spec order, then lagged copies, then action history.
  const std::vector<ChannelSlice>& layout() const { return layout_; }
  // Slices of one channel over all lags (empty if absent).
  std::vector<const ChannelSlice*> Find(std::string_view channel) const;
  // The observation's indices of one channel over all lags, in Find's
  // order (empty if absent): what a mask, a lasso group or a probe covers.
  std::vector<int> Dims(std::string_view channel) const;
  // All labels, one per dimension.
  std::vector<std::string> Labels() const;
  // The most demanding stage of any channel.
  ChannelStage stage() const { return stage_; }

  // Specs derived by channel names (the search and the importance test use these).
  SpaceSpec Restricted(const std::vector<std::string>& keep) const;
  SpaceSpec Without(const std::vector<std::string>& drop) const;
  SpaceSpec Extended(const std::vector<ChannelRequest>& add) const;

  // --- per-step use (no allocation) ---
  // Sizes the runtime for this space.
  void InitRuntime(ObsRuntime& rt) const;
  // Brings mjData to the stage the channels need (positions, velocities,
  // accelerations recomputed from the current qpos/qvel). Changes no state.
  void Refresh(const mjModel& m, mjData& d) const;
  // First observation of an episode: clears the runtime, fills every history
  // frame with o_0 and the action history with zeros.
  void Reset(const mjModel& m, const mjData& d, ObsRuntime& rt, std::span<float> out) const;
  // Observation after a step that applied `action`: shifts the history and
  // writes o_t at the front.
  void Observe(const mjModel& m, const mjData& d, ObsRuntime& rt, std::span<const float> action,
               std::span<float> out) const;

 private:
  // Where one corrupted channel keeps its state in ObsRuntime::corruption:
  // biases (size), the delay ring ((delay + 1) x size), the held values (size).
  struct CorruptionSlot {
    int slice = 0;  // index into layout_ (a base channel)
    int bias = 0, ring = 0, held = 0;
  };
  // Applies every corrupted channel's Corruption to o_t at the front of `out`.
  void Corrupt(ObsRuntime& rt, float* out, bool reset) const;
  // Build once the task's presets are read into `spec`.
  static std::shared_ptr<const ObservationSpace> BuildResolved(const mjModel& m, const DefaultObservationSource* task,
                                                               const SpaceSpec& spec);
  void ComputeBase(const mjModel& m, const mjData& d, ObsRuntime& rt, float* out) const;

  SpaceSpec spec_;
  ObsModelInfo info_;
  std::vector<ChannelSlice> layout_;
  int base_channels_ = 0;  // the first base_channels_ slices are lag 0
  int base_dim_ = 0;
  int dim_ = 0;
  int nu_ = 0;
  ChannelStage stage_ = ChannelStage::kState;
  std::vector<CorruptionSlot> corruption_;
  int corruption_size_ = 0;
  bool counts_contacts_ = false;
  double contact_count_threshold_ = 0.0;
};

}  // namespace obspace
