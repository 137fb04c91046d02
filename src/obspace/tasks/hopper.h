#pragma once
#include "obspace/tasks/task.h"

namespace obspace {
// The Hopper-v4 task definition.
const TaskDefinition& HopperDefinition();
// Gym's health test, exposed for tests.
bool HopperIsHealthy(const mjModel& m, const mjData& d);
}  // namespace obspace
