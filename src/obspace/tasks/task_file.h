// Tasks from files: a YAML task file names an MJCF model and defines the
// rules completely (frame skip, episode length, reward terms, the healthy
// condition and termination, reset noise, Gym's default observation, the
// task's presets and search groups). docs/tasks.md is the reference.
//
// Every name (joint, body, site, sensor) is resolved when the file is
// loaded; a bad key, term or name is one line naming the file, the key and
// the value. The rules are then const and allocation-free per step, like
// C++ code of a task (tests/tasks/task_file_test.cc shows the four
// registered tasks, which are the shipped files models/tasks/<name>.yaml,
// give the numbers of a C++ transcription of Gymnasium's formulas bit for
// bit).
#pragma once

#include <memory>
#include <string>

#include "obspace/tasks/registry.h"

namespace obspace {

// Loads a task file. `path` is a file, or "builtin:tasks/<name>.yaml" for a
// file shipped with obspace (embedded; its model too). The model path in the
// file is relative to the file's folder; `model_path` (when not empty)
// replaces it. `reference` is what a config names to load it again (default:
// `path`).
std::shared_ptr<const TaskModel> LoadTaskFile(const std::string& path, const std::string& model_path = "",
                                              std::string reference = "");

// The rules of a task file on a model compiled elsewhere (TaskModel::FromModel
// of a registered task, whose rules are its shipped file). Throws like
// LoadTaskFile, and naming what the model lacks (the file's `requires`).
std::unique_ptr<Task> LoadTaskFileRules(const std::string& path, const mjModel& m);

// The task file's static facts (name, frame skip, episode length, ...)
// without compiling its model.
TaskSpec ReadTaskFileSpec(const std::string& path);

// The reward term kinds, for errors and docs: "forward_velocity, healthy, ...".
std::string TaskFileTermList();

}  // namespace obspace
