#pragma once
#include "obspace/tasks/task.h"

namespace obspace {
// The InvertedDoublePendulum-v4 task definition.
const TaskDefinition& InvertedDoublePendulumDefinition();
}  // namespace obspace
