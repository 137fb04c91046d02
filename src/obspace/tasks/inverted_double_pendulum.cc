// InvertedDoublePendulum (Gymnasium InvertedDoublePendulum-v4).
//
// Observation (11): qpos[0] (cart x), sin(qpos[1:3]), cos(qpos[1:3]),
//                   clip(qvel, -10, 10), clip(qfrc_constraint, -10, 10).
// Reward: 10 - (0.01 * x_tip^2 + (z_tip - 2)^2) - (1e-3 * qvel[1]^2 + 5e-3 * qvel[2]^2),
//         with the tip = site "tip" as mjData holds it after the step.
// Terminated when z_tip <= 1.
// Reset: qpos0 + U(-0.1, 0.1), qvel 0.1 * N(0, 1).
#include "obspace/tasks/inverted_double_pendulum.h"

#include <cmath>

#include "obspace/tasks/locomotion.h"

namespace obspace {
namespace {

constexpr double kAliveBonus = 10.0;
constexpr double kClip = 10.0;
constexpr double kResetNoise = 0.1;

std::string JointName(const mjModel& m, int dof) {
  const char* n = mj_id2name(&m, mjOBJ_JOINT, m.dof_jntid[dof]);
  return n ? n : std::to_string(dof);
}

class InvertedDoublePendulum final : public Task {
 public:
  explicit InvertedDoublePendulum(const mjModel& m)
      : tip_(RequireId(m, mjOBJ_SITE, "inverted_double_pendulum", "tip")) {
    RequireJointAt(m, "inverted_double_pendulum", "slider", 0);
    RequireJointAt(m, "inverted_double_pendulum", "hinge", 1);
    RequireJointAt(m, "inverted_double_pendulum", "hinge2", 2);
    RequireActuators(m, "inverted_double_pendulum", 1);
  }

  void ApplyResetNoise(const mjModel& m, mjData& d, Rng& rng) const override {
    AddUniformNormalNoise(m, d, rng, kResetNoise, kResetNoise);
  }

  StepOutcome Evaluate(const mjModel&, const mjData& d, const StepContext&,
                       StepInfo& info) const override {
    const double x = d.site_xpos[3 * tip_ + 0];
    const double y = d.site_xpos[3 * tip_ + 2];
    const double dist_penalty = 0.01 * x * x + (y - 2) * (y - 2);
    const double v1 = d.qvel[1];
    const double v2 = d.qvel[2];
    const double vel_penalty = 1e-3 * v1 * v1 + 5e-3 * v2 * v2;
    info.AddTerm("alive_bonus", kAliveBonus);
    info.AddTerm("distance_penalty", -dist_penalty);
    info.AddTerm("velocity_penalty", -vel_penalty);
    StepOutcome out;
    out.reward = kAliveBonus - dist_penalty - vel_penalty;
    out.terminated = y <= 1.0;
    return out;
  }

  std::vector<std::string> DefaultObservationLabels(const mjModel& m) const override {
    std::vector<std::string> out = {"qpos[slider]"};
    for (int i = 1; i < m.nq; ++i) out.push_back("sin(qpos[" + JointName(m, i) + "])");
    for (int i = 1; i < m.nq; ++i) out.push_back("cos(qpos[" + JointName(m, i) + "])");
    AppendDofLabels(m, "qvel", 0, out);
    AppendDofLabels(m, "qfrc_constraint", 0, out);
    return out;
  }

  int DefaultObservationDim(const mjModel& m) const override { return 1 + 2 * (m.nq - 1) + 2 * m.nv; }

  void DefaultObservation(const mjModel& m, const mjData& d, float* out) const override {
    int k = 0;
    out[k++] = static_cast<float>(d.qpos[0]);
    for (int i = 1; i < m.nq; ++i) out[k++] = static_cast<float>(std::sin(d.qpos[i]));
    for (int i = 1; i < m.nq; ++i) out[k++] = static_cast<float>(std::cos(d.qpos[i]));
    WriteClipped(d.qvel, m.nv, kClip, out + k);
    WriteClipped(d.qfrc_constraint, m.nv, kClip, out + k + m.nv);
  }

 private:
  int tip_;  // site id of the pole tip
};

}  // namespace

const TaskDefinition& InvertedDoublePendulumDefinition() {
  static const TaskDefinition def{
      TaskSpec{"inverted_double_pendulum", "InvertedDoublePendulum-v4",
               "inverted_double_pendulum.xml", /*frame_skip=*/5, /*max_episode_steps=*/1000,
               /*paper_hidden=*/{64, 64}},
      [](const mjModel& m) -> std::unique_ptr<Task> {
        return std::make_unique<InvertedDoublePendulum>(m);
      }};
  return def;
}

}  // namespace obspace
