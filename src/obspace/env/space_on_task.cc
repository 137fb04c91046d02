// ObservationSpace::Build on a TaskModel: here, above tasks/ and obs/, so that
// obs/ includes nothing of tasks/ (docs/architecture.md).
#include "obspace/obs/space.h"
#include "obspace/tasks/registry.h"

namespace obspace {

std::shared_ptr<const ObservationSpace> ObservationSpace::Build(const TaskModel& task, const SpaceSpec& spec) {
  return Build(task.model(), &task.rules(), spec);
}

}  // namespace obspace
