// ObservationSpace::Build on a TaskModel and spaces read with a task's own
// presets: here, above tasks/ and obs/, so that obs/ includes nothing of
// tasks/ (docs/architecture.md).
#include "obspace/env/space_on_task.h"

#include <stdexcept>

namespace obspace {

std::shared_ptr<const ObservationSpace> ObservationSpace::Build(const TaskModel& task, const SpaceSpec& spec) {
  return Build(task.model(), &task.rules(), spec);
}

SpaceSpec ParseSpaceOnTask(std::string_view text, const TaskModel& task) {
  try {
    return ParseSpaceSpec(text);
  } catch (const std::invalid_argument&) {
    const TaskPresetList& own = task.rules().TaskPresets();
    if (own.empty()) throw;
    try {
      return ParseSpaceSpec(text, &own);
    } catch (const std::invalid_argument& e) {
      std::string names;
      for (const NamedChannels& p : own) names += (names.empty() ? "" : ", ") + p.name;
      throw std::invalid_argument(std::string(e.what()) + "; task '" + task.spec().name + "' presets: " + names);
    }
  }
}

SpaceSpec ParseSpaceOnTask(std::string_view text, const std::string& task) {
  try {
    return ParseSpaceSpec(text);
  } catch (const std::invalid_argument&) {
    if (task.empty()) throw;
    return ParseSpaceOnTask(text, *TaskModel::Load(task));
  }
}

SpaceSpec ParseSpaceOnTasks(std::string_view text, const std::vector<std::string>& tasks) {
  try {
    return ParseSpaceSpec(text);
  } catch (const std::invalid_argument&) {
    for (const std::string& t : tasks) {
      try {
        return ParseSpaceOnTask(text, t);
      } catch (const std::invalid_argument&) {
      }
    }
    throw;
  }
}

}  // namespace obspace
