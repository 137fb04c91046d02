// ObservationSpace::Build on a TaskModel and spaces read with a task's own
// presets: here, above tasks/ and obs/, so that obs/ includes nothing of
// tasks/ (docs/architecture.md).
#include "obspace/env/space_on_task.h"

#include <optional>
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
    // Every task that reads the text must read it as the same channels: one
    // entry serves every task of the grid.
    std::optional<SpaceSpec> found;
    std::string found_on;
    for (const std::string& t : tasks) {
      std::optional<SpaceSpec> here;
      try {
        here = ParseSpaceOnTask(text, t);
      } catch (const std::invalid_argument&) {
        continue;
      }
      if (found && here->ToString() != found->ToString()) {
        throw std::invalid_argument("space '" + std::string(text) + "' is '" + found->ToString() + "' on " + found_on +
                                    " and '" + here->ToString() + "' on " + t +
                                    ": a task's own preset must name the same channels on every task of the grid "
                                    "(spell the channels, or give each task its own experiment)");
      }
      if (!found) {
        found = here;
        found_on = t;
      }
    }
    if (found) return *found;
    throw;
  }
}

}  // namespace obspace
