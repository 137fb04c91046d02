// Observation channels: one declarative table, one compute function per row.
//
// A channel is a named, model-derived quantity (the paper's Table 2 and more).
// Its row says what it is (name, the paper's term, semantic group), how big it
// is on a given model, how each dimension is labelled, which MuJoCo stage it
// needs, whether real hardware measures it without state estimation, and its
// nominal bounds. Presets, search groups, docs and legends derive from this
// table; nothing lists channels twice.
#pragma once

#include <mujoco/mujoco.h>

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "obspace/config/schema.h"
#include "obspace/util/rng.h"

namespace obspace {

class DefaultObservationSource;

// Semantic groups (the search of Algorithm 1 adds whole groups).
enum class ChannelGroup {
  kJoint,           // encoders and generalized coordinates
  kImu,             // root orientation, rate, linear acceleration
  kRootPosition,    // C_1 and its height
  kRootVelocity,    // C_1 dot
  kCartesian,       // per-body COM positions, velocities, orientations
  kContact,         // contact flags
  kPreviousAction,  // a_{t-1}
  kSensor,          // the model's own <sensor>s (sensor:<name>)
  kProbe,           // the paper's "malicious" candidates (x, t, frame, noise, ...)
  kDefault,         // Gym's default observation (OAI)
};

// What must be fresh in mjData before the channel is read (see docs/observations.md).
enum class ChannelStage {
  kState,         // qpos / qvel / time / sensors / env counters only
  kPosition,      // body poses: refreshed with mj_kinematics + mj_comPos
  kVelocity,      // body velocities: additionally mj_comVel
  kAcceleration,  // body accelerations: additionally mj_rnePostConstraint
  kForward,       // the model's sensors at the current state: mj_forward (then mj_rnePostConstraint)
};

const char* GroupName(ChannelGroup g);
const char* StageName(ChannelStage s);

// Model facts every channel may need, resolved once per model (names -> ids).
struct ObsModelInfo {
  int root_body = -1;            // first body below the world that carries joints
  int root_x_qpos = -1;          // qpos index of the root's horizontal x, -1 if none
  int imu_site = -1;             // site "imu" if the model has one, else -1 (root body frame)
  std::vector<int> root_joints;  // joints of the root body
  std::vector<int> joints;       // hinge / slide joints below the root (q_jt)
  std::vector<int> q_index;      // qpos indices of q = [q_root without x, q_jt]
  std::vector<int> bodies;       // all bodies but the world (C_1..N); bodies[0] is the root
  std::vector<int> touch;        // touch sensor ids (the paper's contact sites)
  const DefaultObservationSource* task = nullptr;  // the task's default observation (OAI); may be null

  // Resolves everything from a model. `task` may be null (no OAI channel).
  static ObsModelInfo Resolve(const mjModel& m, const DefaultObservationSource* task);
};

// How a channel's sensor misbehaves, applied in this order to every
// dimension (docs/observations.md, "Corruption"): m_t = quant(x_t + bias +
// noise_t); the policy gets m_{t-delay}, or with probability `dropout` the
// value it got last; then clip to [-clip, clip] and multiply by `scale`.
// All zero (scale 1): the channel as computed.
struct Corruption {
  double noise = 0.0;          // std of additive Gaussian noise, drawn every step
  double noise_uniform = 0.0;  // half-width of additive uniform noise, every step
  double bias = 0.0;           // std of a Gaussian bias drawn at reset, constant in the episode
  double quant = 0.0;          // resolution: round to a multiple of quant (an encoder's step)
  int delay = 0;               // control steps between measurement and delivery
  double dropout = 0.0;        // per-step probability that the last delivered value is held
  double clip = 0.0;           // > 0: clip to [-clip, clip]
  double scale = 1.0;          // multiply last
  bool Active() const { return !(*this == Corruption{}); }
  // This corruption with every field `more` sets (non-default) taken from `more`.
  Corruption Overlay(const Corruption& more) const;
  bool operator==(const Corruption&) const = default;
};

// One field of Corruption, declared once: its key (in a space's channel
// options, `--corruption`, experiment files), its meaning and valid values.
// Parsing, the canonical text (and so trial ids), Overlay, layout.json and
// the docs all read CorruptionFields(); a new field is one row there
// (config/schema.h's NumberField: key, meaning, valid values, member, check).
using CorruptionField = config::NumberField<Corruption>;
// In the order of the canonical text: noise, noise_uniform, bias, quant, delay, dropout, clip, scale.
std::span<const CorruptionField> CorruptionFields();
// "noise, noise_uniform, ..." for messages.
std::string CorruptionKeys();
// Sets the field `key` from text. False when no field has that key; throws
// std::invalid_argument "<key>=<value> is invalid: must be ..." or "bad value
// '<value>' for option '<key>' (a number)".
bool SetCorruptionField(Corruption& c, const std::string& key, const std::string& value);
// The fields that differ from none as "noise=0.1;delay=2" (a channel's
// options' text), and back; the parse throws std::invalid_argument
// "corruption '<text>': ..." naming the bad item.
std::string CorruptionText(const Corruption& c);
Corruption ParseCorruptionText(const std::string& text);

// Per-channel options given by the user (YAML or CLI).
struct ChannelOptions {
  int dim = 0;                  // size for sized probes (noise); 0 = the channel's default
  double contact_threshold = 0.0;  // touch force (N) above which a contact flag is on
  Corruption corruption;           // the sensor's noise, bias, delay, ... (default: none)
  // Resolved when a space is built, never set by users: the model object a
  // named channel reads (the sensor id of sensor:<name>); -1 in specs.
  int object = -1;
  // No option given (the object aside): the channel as a preset lists it.
  bool Plain() const;
  bool operator==(const ChannelOptions&) const = default;
};

// A channel's own options beyond its corruption, each declared once like
// CorruptionFields: its key in a space's channel options, meaning, valid
// values and member. Reading, printing (SpaceSpec::ToString), Plain() and
// the unknown-option error all read ChannelOptionFields(); a new option is
// one row there and its member above. 0 means "not given" for each.
using ChannelOptionField = config::NumberField<ChannelOptions>;
std::span<const ChannelOptionField> ChannelOptionFields();

// Dynamic, per-env inputs of the channels that are not in mjData.
struct ObsRuntime {
  std::vector<float> prev_action;    // a_{t-1}; zero at episode start
  std::vector<float> contact_count;  // cumulative contact flags this episode
  int64_t frame = 0;                 // env steps since reset
  Rng noise_rng;                     // stream of the noise probe
  // Corrupted channels: per-episode biases, delay rings, held values
  // (ObservationSpace's corruption slots), and their own random stream.
  std::vector<float> corruption;
  Rng corruption_rng;
};

// Everything a compute function reads.
struct ChannelInput {
  const mjModel& m;
  const mjData& d;
  const ObsModelInfo& info;
  const ChannelOptions& opt;
  ObsRuntime& rt;
};

// One row of the channel table.
struct ChannelDef {
  const char* name;         // identifier used in configs, e.g. "q_jt_dot"
  const char* paper;        // the paper's term, e.g. "q_jt dot"
  const char* description;  // one line for `obspace channels` and docs
  ChannelGroup group;
  ChannelStage stage;
  bool hardware;            // measurable on a real robot without state estimation
  double lo, hi;            // nominal bounds of every dimension
  // Units of every dimension ("rad", "m/s^2", "1" for unitless); a few name
  // where they come from instead, resolved per dimension by DimensionUnits:
  // "joint" / "joint/s" (rad or m by joint type), "qpos" / "qvel", "sensor"
  // (by the MJCF sensor's type), "actuator" (the actuator's ctrl units), "oai".
  const char* units;
  int (*dim)(const mjModel& m, const ObsModelInfo& info, const ChannelOptions& opt);
  void (*labels)(const mjModel& m, const ObsModelInfo& info, const ChannelOptions& opt,
                 std::vector<std::string>& out);
  void (*compute)(const ChannelInput& in, float* out);
  // The search candidate group (Algorithm 1's semantic grouping) this channel
  // is proposed in, named as in the paper's Table 3; null: not proposed. The
  // search's groups are read from this column (SemanticGroups).
  const char* search_group = nullptr;
};

// The channel table.
std::span<const ChannelDef> Channels();

// Finds a channel by name; nullptr if none. Every "sensor:<name>" finds the
// sensor row (the name is resolved on a model by ResolveChannelObject).
const ChannelDef* FindChannel(std::string_view name);

// The prefix of the model's sensor channels: "sensor:<name of a <sensor>>".
inline constexpr std::string_view kSensorPrefix = "sensor:";

// For a named channel (sensor:<name>), the model object it reads; -1 for
// the table's own channels. Throws std::invalid_argument naming the bad
// sensor and the model's sensors.
int ResolveChannelObject(const mjModel& m, std::string_view name);

// Every channel name with at least one dimension on this model, in table
// order, the sensor row expanded into one sensor:<name> per named sensor.
std::vector<std::string> ChannelNamesOn(const mjModel& m, const ObsModelInfo& info);

// The same, comma-separated.
std::string ChannelNameList(const mjModel& m, const ObsModelInfo& info);

// The units of each dimension of `slice` (a channel's slice of a space
// built on `m`): the table's units, with joint, sensor and actuator units
// resolved on the model ("rad" for a hinge, "m" for a slide).
struct ChannelSlice;
std::vector<std::string> DimensionUnits(const mjModel& m, const ObsModelInfo& info, const ChannelSlice& slice);

// Units of a MuJoCo sensor's values, by its type ("m/s^2" for an accelerometer).
std::string SensorUnits(const mjModel& m, int sensor);

// The MJCF element of a sensor type ("accelerometer" for mjSENS_ACCELEROMETER).
const char* SensorTypeName(int type);

// A channel's units in words, model-independent ("rad", "rad or m, by joint type").
std::string UnitsText(const ChannelDef& def);

// The units of a channel's dimensions on a model, in short: one unit, or the
// distinct ones joined by "," ("m,rad" for a slide and hinges).
std::string ShortUnits(const std::vector<std::string>& units);

// Euler angles (roll about x, pitch about y, yaw about z; R = Rz * Ry * Rx) of a
// row-major 3x3 rotation matrix.
void MatToEuler(const mjtNum* mat, double* rpy);

}  // namespace obspace
