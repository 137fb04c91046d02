// Where a training step's time goes (sac_bench --profile, docs/performance.md):
// wall-clock seconds summed over the steps profiled, by phase. Nothing is
// timed unless a profile is attached (SacLearner::set_profile), and
// attaching one changes no number: it only reads the clock between phases.
#pragma once

#include <chrono>
#include <cstdint>

namespace obspace {

struct StepProfile {
  int64_t steps = 0, updates = 0;
  // The learn loop (rl/learner.cc), per env step.
  double act = 0.0;     // the policy's action (or the random one before learning_starts)
  double env = 0.0;     // env step, and reset at an episode's end
  double store = 0.0;   // replay insert, episode bookkeeping, observation copies
  double sample = 0.0;  // minibatch gather
  double update = 0.0;  // the backend's Update, all of it
  double rest = 0.0;    // parts and callbacks (logging, evaluation, checkpoints)
  // Inside the fused backend's Update (parts of `update`).
  double noise = 0.0;    // dropout masks and reparameterization noise
  double gemm = 0.0;     // matrix products (oneDNN or OpenBLAS)
  double convert = 0.0;  // fp32 -> bf16 operand conversions (bf16 only)
  double adam = 0.0;     // Adam steps (with the Polyak step fused in)
};

// Adds the seconds from construction (or the last Lap) to a phase of a
// profile; does nothing without one.
class ProfileClock {
 public:
  explicit ProfileClock(StepProfile* p) : p_(p) {
    if (p_) t_ = std::chrono::steady_clock::now();
  }
  void Lap(double StepProfile::*phase) {
    if (!p_) return;
    const auto now = std::chrono::steady_clock::now();
    p_->*phase += std::chrono::duration<double>(now - t_).count();
    t_ = now;
  }

 private:
  StepProfile* p_;
  std::chrono::steady_clock::time_point t_{};
};

}  // namespace obspace
