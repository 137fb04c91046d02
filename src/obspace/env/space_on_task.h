// A space's text read on a task: the paper's presets and channels, and where
// those do not name an item, the task's own presets (a task file's
// `presets:`). Here, above tasks/ and obs/, so obs/ includes nothing of tasks/.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/tasks/registry.h"

namespace obspace {

// ParseSpaceSpec(text); when that refuses an item and `task` has presets of
// its own, ParseSpaceSpec(text, its presets) (a new preset of a task file
// becomes its channels). A text the plain parse accepts is read as before
// (a redefined preset keeps its name; Build reads it with the task's). Throws
// std::invalid_argument: the plain parse's error, with the task's own preset
// names when it has some.
SpaceSpec ParseSpaceOnTask(std::string_view text, const TaskModel& task);
// The same on a task by name (a registered task or a task file path),
// loaded only when the plain parse refuses the text.
SpaceSpec ParseSpaceOnTask(std::string_view text, const std::string& task);
// On the first of `tasks` whose own presets read the text (an experiment's
// grid: a space entry serves every task).
SpaceSpec ParseSpaceOnTasks(std::string_view text, const std::vector<std::string>& tasks);

}  // namespace obspace
