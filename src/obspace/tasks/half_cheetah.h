#pragma once
#include "obspace/tasks/task.h"

namespace obspace {
// The HalfCheetah-v4 task definition.
const TaskDefinition& HalfCheetahDefinition();
}  // namespace obspace
