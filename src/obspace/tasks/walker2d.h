#pragma once
#include "obspace/tasks/task.h"

namespace obspace {
// The Walker2d-v4 task definition.
const TaskDefinition& Walker2dDefinition();
// Gym's health test, exposed for tests.
bool Walker2dIsHealthy(const mjData& d);
}  // namespace obspace
