// What the obs room needs of a task: Gym's default observation (the OAI
// channel). Tasks implement it; obs/ reads it through this interface, so
// tasks/ and obs/ sit side by side above sim/ and neither includes the other.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace obspace {

// A named list of channel or preset names (a task's own preset or search group).
struct NamedChannels {
  std::string name;
  std::vector<std::string> items;
  bool operator==(const NamedChannels&) const = default;
};

class DefaultObservationSource {
 public:
  virtual ~DefaultObservationSource() = default;
  // Size of Gym's default observation for this model.
  virtual int DefaultObservationDim(const mjModel& m) const = 0;
  // Writes Gym's default observation (DefaultObservationDim floats).
  virtual void DefaultObservation(const mjModel& m, const mjData& d, float* out) const = 0;
  // One label per element of the default observation, e.g. "qpos[rootz]".
  virtual std::vector<std::string> DefaultObservationLabels(const mjModel& m) const = 0;
  // Presets the task defines or redefines (e.g. an RS made of its own
  // sensors); a redefined preset also changes the paper's presets built on
  // it (rs+c, ours, ours+x are RS plus more). Empty: the paper's presets.
  virtual const std::vector<NamedChannels>& TaskPresets() const { return kNone; }
  // The search's candidate groups on this task; empty: the paper's semantic groups.
  virtual const std::vector<NamedChannels>& SearchGroups() const { return kNone; }

 private:
  static inline const std::vector<NamedChannels> kNone{};
};

}  // namespace obspace
