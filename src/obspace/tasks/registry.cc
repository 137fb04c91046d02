#include "obspace/tasks/registry.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "obspace/models/embedded.h"
#include "obspace/tasks/half_cheetah.h"
#include "obspace/tasks/hopper.h"
#include "obspace/tasks/inverted_double_pendulum.h"
#include "obspace/tasks/walker2d.h"

namespace obspace {
namespace {

// The registry table: one row per task.
const TaskDefinition* const kTasks[] = {
    &HopperDefinition(),
    &Walker2dDefinition(),
    &HalfCheetahDefinition(),
    &InvertedDoublePendulumDefinition(),
};

std::string Lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace

std::span<const TaskDefinition* const> RegisteredTasks() { return kTasks; }

std::string TaskNameList() {
  std::string out;
  for (const TaskDefinition* t : kTasks) {
    if (!out.empty()) out += ", ";
    out += t->spec.name;
  }
  return out;
}

const TaskDefinition& FindTask(std::string_view name) {
  const std::string key = Lower(name);
  for (const TaskDefinition* t : kTasks) {
    const std::string gym = Lower(t->spec.gym_id);
    const std::string unversioned = gym.substr(0, gym.rfind('-'));
    if (key == t->spec.name || key == gym || key == unversioned) return *t;
  }
  throw std::invalid_argument("unknown task '" + std::string(name) +
                              "'; valid tasks: " + TaskNameList() +
                              " (Gymnasium ids such as Hopper-v4 are accepted too)");
}

std::shared_ptr<const TaskModel> TaskModel::FromModel(const TaskDefinition& def, ModelPtr model,
                                                      std::string source) {
  auto tm = std::shared_ptr<TaskModel>(new TaskModel());
  tm->def_ = &def;
  tm->rules_ = def.make(*model);
  tm->model_ = std::move(model);
  tm->source_ = std::move(source);
  return tm;
}

std::shared_ptr<const TaskModel> TaskModel::Load(std::string_view task_name,
                                                 const std::string& model_path) {
  const TaskDefinition& def = FindTask(task_name);
  if (!model_path.empty()) return FromModel(def, LoadModelFromFile(model_path), model_path);
  const std::string_view xml = EmbeddedModel(def.spec.model_file);
  if (xml.empty()) {
    throw std::runtime_error("built-in model '" + def.spec.model_file + "' is not embedded");
  }
  return FromModel(def, LoadModelFromString(xml, def.spec.model_file),
                   "builtin:" + def.spec.model_file);
}

}  // namespace obspace
