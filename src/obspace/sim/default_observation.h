// What the obs room needs of a task: Gym's default observation (the OAI
// channel). Tasks implement it; obs/ reads it through this interface, so
// tasks/ and obs/ sit side by side above sim/ and neither includes the other.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace obspace {

class DefaultObservationSource {
 public:
  virtual ~DefaultObservationSource() = default;
  // Size of Gym's default observation for this model.
  virtual int DefaultObservationDim(const mjModel& m) const = 0;
  // Writes Gym's default observation (DefaultObservationDim floats).
  virtual void DefaultObservation(const mjModel& m, const mjData& d, float* out) const = 0;
  // One label per element of the default observation, e.g. "qpos[rootz]".
  virtual std::vector<std::string> DefaultObservationLabels(const mjModel& m) const = 0;
};

}  // namespace obspace
