// A trained policy taken to a robot: the actor as plain data (no backend, no
// training code), its observation contract (layout.json), and the three
// files `obspace deploy` writes: policy.onnx, policy.c / policy.h and
// layout.json, with the parity check of all of them against obspace's own
// policy (docs/deploy.md).
//
// The deployed input is what the robot's sensors give, channel by channel in
// the layout's order; whatever obspace does to it before the network (a
// channel's `clip` and `scale` options) happens inside the model. A space
// without clip or scale takes exactly the env's observation.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/rl/config.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/rng.h"

namespace obspace {

// One fully connected layer, weights row-major [out x in] (torch::nn::Linear's order).
struct DenseLayer {
  int in = 0, out = 0;
  std::vector<float> weight, bias;
};

// The actor of a SAC policy: ReLU layers, then the mean and log-std heads.
struct ActorNetwork {
  std::vector<DenseLayer> hidden;
  DenseLayer mean, log_std;
  double log_std_min = -20.0, log_std_max = 2.0;
};

// Where a dimension of the observation comes from on the robot.
struct LayoutEntry {
  std::string channel;    // channel name ("sensor:imu_acc", "q_jt") or "action_history"
  int lag = 0;            // 0 = the newest frame o_t; k = o_{t-k} (action history: a_{t-k})
  int offset = 0, size = 0;
  std::vector<std::string> labels, units;  // per dimension
  std::string description;                  // the channel table's line
  bool hardware = false;                    // a real robot measures it without state estimation
  std::string source;                       // which sensor, joints or bodies give it
  double lo = 0.0, hi = 0.0;                // nominal bounds (the channel table's)
  Corruption corruption;                    // what it was trained with (noise, delay, ...)
};

// A trained policy as it deploys.
class DeployedPolicy {
 public:
  // Reads a run folder (`obspace train`), an experiment's trial folder, or
  // a search folder or one of its job folders (the selected space's trained
  // candidate). Throws std::invalid_argument with one line naming the folder
  // and what it lacks (no policy, a folder of another kind, a search whose
  // selected space was never trained as such, with the command to train it).
  static DeployedPolicy Load(const std::string& dir);
  // The policy of a checkpoint or policy file (policy.ckpt, checkpoint.ckpt).
  static DeployedPolicy LoadFile(const std::string& path);

  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }
  // The action (act_dim floats, in the actuators' units) for an observation
  // as the env gives it (obspace.make's, the recorded one). Deterministic:
  // the mean through tanh, scaled to ctrlrange; else a sample with `rng`.
  void Predict(std::span<const float> env_obs, std::span<float> action, bool deterministic = true,
               Rng* rng = nullptr) const;
  // The same for the deployed input: the sensors' raw values, clipped and
  // scaled as training did (policy.onnx and policy.c compute exactly this).
  void Act(std::span<const float> sensors, std::span<float> action) const;
  // The env observation that a raw sensor vector becomes (clip, then scale).
  void Preprocess(std::span<const float> sensors, std::span<float> obs) const;
  // The deployed input that gives an env observation (its inverse where it
  // has one: obs / scale; clipping is idempotent). Parity checks feed these.
  void ToSensors(std::span<const float> env_obs, std::span<float> sensors) const;
  bool has_preprocessing() const { return has_pre_; }

  const TrainConfig& config() const { return config_; }
  const std::shared_ptr<const TaskModel>& task() const { return task_; }
  const std::shared_ptr<const ObservationSpace>& space() const { return space_; }
  const ActorNetwork& network() const { return net_; }
  const std::vector<LayoutEntry>& layout() const { return layout_; }
  // Per observation dimension: clip bounds (+-inf without) and scale.
  const std::vector<float>& clip_lo() const { return clip_lo_; }
  const std::vector<float>& clip_hi() const { return clip_hi_; }
  const std::vector<float>& scale() const { return scale_; }
  // action = mid + half * tanh(mean): ctrlrange's centre and half-width.
  const std::vector<float>& action_mid() const { return mid_; }
  const std::vector<float>& action_half() const { return half_; }
  std::vector<std::string> action_names() const;
  // Where it came from: the folder or file read, and the programs that trained it.
  const std::string& origin() const { return origin_; }
  const std::string& provenance() const { return provenance_; }

 private:
  TrainConfig config_;
  std::shared_ptr<const TaskModel> task_;
  std::shared_ptr<const ObservationSpace> space_;
  ActorNetwork net_;
  std::vector<LayoutEntry> layout_;
  std::vector<float> clip_lo_, clip_hi_, scale_, mid_, half_;
  bool has_pre_ = false;
  int obs_dim_ = 0, act_dim_ = 0;
  std::string origin_, provenance_;
};

// The observation contract as JSON: every entry in order (channel, lag,
// offset, size, labels, units, source, bounds, corruption), the actions
// (actuator names, ctrlrange), the control dt and the history's frame order.
std::string LayoutJson(const DeployedPolicy& p);

// policy.onnx: input `obs` float32 [batch, obs_dim], output `actions`
// float32 [batch, act_dim], opset 17, the layout and provenance in metadata_props.
std::string OnnxModel(const DeployedPolicy& p);

// Evaluates an ONNX model of the ops OnnxModel writes (Gemm, Relu, Tanh,
// Add, Mul, Min, Max) read back from its bytes, for `n` inputs of `dim`
// floats each (row-major). Throws std::invalid_argument on a model it cannot read.
std::vector<float> EvaluateOnnx(const std::string& model_bytes, std::span<const float> inputs, int n);

// The metadata_props of an ONNX model's bytes, as key/value pairs in order.
std::vector<std::pair<std::string, std::string>> OnnxMetadata(const std::string& model_bytes);

// policy.h and policy.c: C99, no heap, weights as const arrays, functions
// <name>_act, <name>_self_check and the history helper (docs/deploy.md).
struct CSources {
  std::string header, source;
};
CSources CCode(const DeployedPolicy& p, const std::string& name, std::span<const float> example_sensors);

// What `obspace deploy` writes into `out_dir` (created; replaced whole if it
// exists and holds an earlier deployment, never half-written).
struct DeployFiles {
  std::string onnx, header, source, layout;
};
DeployFiles WriteDeployment(const DeployedPolicy& p, const std::string& out_dir, const std::string& name);

// The parity check: actions of obspace's policy, of the C code (compiled
// with the system's C compiler) and of the ONNX model (onnxruntime when a
// Python with it is found, else EvaluateOnnx) on observations recorded from
// `episodes` deterministic episodes.
struct ParityReport {
  int observations = 0;
  double c_max_diff = -1.0;     // < 0: not run (c_note says why)
  double onnx_max_diff = -1.0;  // < 0: not run
  std::string c_note, onnx_note;  // how each ran ("cc -std=c99 ...", "onnxruntime 1.20.1 in python3")
  bool self_check = false;        // <name>_self_check() returned 1
};
ParityReport VerifyDeployment(const DeployedPolicy& p, const DeployFiles& files, const std::string& name,
                              int episodes, uint64_t seed, int max_steps);

// The recorded observations of VerifyDeployment: `episodes` deterministic
// episodes of the policy (at most max_steps steps each), as deployed inputs,
// row-major.
std::vector<float> RecordSensorInputs(const DeployedPolicy& p, int episodes, uint64_t seed, int max_steps);

}  // namespace obspace
