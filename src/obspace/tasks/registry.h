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

// Everything about a task that never changes during a run: the compiled model,
// the task rules with their resolved ids, and derived sizes. Built once, shared
// const between any number of Env instances (each owns its own mjData).
class TaskModel {
 public:
  // Loads the task's built-in model, or `model_path` when not empty.
  static std::shared_ptr<const TaskModel> Load(std::string_view task_name,
                                               const std::string& model_path = "");
  // Builds a task from an already-compiled model (tests, user models).
  static std::shared_ptr<const TaskModel> FromModel(const TaskDefinition& def, ModelPtr model,
                                                    std::string source);

  const TaskSpec& spec() const { return def_->spec; }
  const mjModel& model() const { return *model_; }
  const ModelPtr& model_ptr() const { return model_; }
  const Task& rules() const { return *rules_; }
  const std::string& source() const { return source_; }  // path or "builtin:<file>"
  double dt() const { return model_->opt.timestep * def_->spec.frame_skip; }
  int action_dim() const { return model_->nu; }
  int default_obs_dim() const { return rules_->DefaultObservationDim(*model_); }

 private:
  TaskModel() = default;
  const TaskDefinition* def_ = nullptr;
  ModelPtr model_;
  std::unique_ptr<Task> rules_;
  std::string source_;
};

}  // namespace obspace
