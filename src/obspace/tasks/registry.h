// The task registry (one row per task) and TaskModel, the static half of an env.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "obspace/sim/model.h"
#include "obspace/tasks/task.h"

namespace obspace {

// All registered tasks, in registry order.
std::span<const TaskDefinition* const> RegisteredTasks();

// Finds a task by registry name ("hopper"), Gymnasium id ("Hopper-v4") or the id
// without version ("Hopper"), case-insensitively. Throws std::invalid_argument
// naming the bad value and listing the valid names.
const TaskDefinition& FindTask(std::string_view name);

// Comma-separated list of registry names, for error messages and help.
std::string TaskNameList();

// Comma-separated names of the task files shipped with obspace beyond the
// registered tasks (models/tasks/, e.g. "ant").
std::string ShippedTaskNameList();

// True when `task` names a task file (ends in .yaml or .yml) rather than a
// registered task.
bool IsTaskFilePath(std::string_view task);

// The static facts of a task named as the CLI and configs name it: a
// registry name, a Gymnasium id, a task file path, or the name of a task
// file shipped with obspace (models/tasks/, e.g. "ant"). Reads a task
// file's own keys only (its model is not compiled). Throws
// std::invalid_argument naming the bad value.
TaskSpec TaskSpecOf(std::string_view task);

// The form of `task` that configs and stores record: the registry name
// ("Hopper-v4" -> "hopper"), a shipped task file's name, or a task file
// path as given (after checking that it parses). Throws like TaskSpecOf.
std::string CanonicalTaskReference(std::string_view task);

// For a task file path: a hash of the file's text and its model's text
// (16 hex digits), so that results of an edited robot never pass for the
// old one's; "" for registered and shipped tasks (their versions are the
// program's). Throws like TaskSpecOf.
std::string TaskContentHash(std::string_view task);

// Throws unless `task` loads (TaskModel::Load): a registered task, or a
// task file whose model compiles and whose terms resolve.
void CheckTask(std::string_view task);

// Everything about a task that never changes during a run: the compiled model,
// the task rules with their resolved ids, and derived sizes. Built once, shared
// const between any number of Env instances (each owns its own mjData).
class TaskModel {
 public:
  // Loads a task as TaskSpecOf names it: a registered task with its
  // built-in model (or `model_path` when not empty), or a task file
  // (tasks/task_file.h; `model_path` then replaces the file's model).
  // Compiled once per process: the same name, model and file contents give
  // the same shared TaskModel (an edited task file or model compiles again;
  // files its model includes are not part of the key).
  static std::shared_ptr<const TaskModel> Load(std::string_view task_name,
                                               const std::string& model_path = "");
  // Builds a task from an already-compiled model (tests, user models).
  static std::shared_ptr<const TaskModel> FromModel(const TaskDefinition& def, ModelPtr model,
                                                    std::string source);
  // Builds a task from its facts and rules (task files). `reference` is the
  // text that loads it again (the task file's path).
  static std::shared_ptr<const TaskModel> FromRules(TaskSpec spec, ModelPtr model, std::unique_ptr<Task> rules,
                                                    std::string source, std::string reference);

  const TaskSpec& spec() const { return spec_; }
  // What a config names to load this task again: the registry name, or the task file.
  const std::string& reference() const { return reference_; }
  const mjModel& model() const { return *model_; }
  const ModelPtr& model_ptr() const { return model_; }
  const Task& rules() const { return *rules_; }
  const std::string& source() const { return source_; }  // path or "builtin:<file>"
  double dt() const { return model_->opt.timestep * spec_.frame_skip; }
  int action_dim() const { return model_->nu; }
  int default_obs_dim() const { return rules_->DefaultObservationDim(*model_); }

 private:
  TaskModel() = default;
  TaskSpec spec_;
  ModelPtr model_;
  std::unique_ptr<Task> rules_;
  std::string source_;
  std::string reference_;
};

}  // namespace obspace
