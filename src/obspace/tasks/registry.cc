#include "obspace/tasks/registry.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "obspace/util/files.h"

#include "obspace/models/embedded.h"
#include "obspace/tasks/half_cheetah.h"
#include "obspace/tasks/hopper.h"
#include "obspace/tasks/inverted_double_pendulum.h"
#include "obspace/tasks/task_file.h"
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

bool IsRegisteredName(std::string_view name) {
  for (const TaskDefinition* t : kTasks)
    if (name == t->spec.name) return true;
  return false;
}

}  // namespace

std::span<const TaskDefinition* const> RegisteredTasks() { return kTasks; }

std::string ShippedTaskNameList() {
  std::string out;
  for (std::string_view f : EmbeddedModelNames()) {
    if (!f.starts_with("tasks/")) continue;
    std::string name(f.substr(6, f.size() - 6 - 5));
    if (IsRegisteredName(name)) continue;  // the built-in tasks' own files
    out += (out.empty() ? "" : ", ") + name;
  }
  return out;
}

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
                              " (Gymnasium ids such as Hopper-v4 are accepted too), a shipped task file (" +
                              ShippedTaskNameList() + ") or a task file path ending in .yaml");
}

bool IsTaskFilePath(std::string_view task) {
  const std::string t = Lower(task);
  return t.ends_with(".yaml") || t.ends_with(".yml");
}

namespace {

// A task file shipped with obspace (models/tasks/<name>.yaml, embedded), or "".
std::string ShippedTaskFile(std::string_view name) {
  const std::string file = "tasks/" + Lower(name) + ".yaml";
  return EmbeddedModel(file).empty() ? std::string() : file;
}

bool IsRegistered(std::string_view name) {
  try {
    FindTask(name);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

}  // namespace

TaskSpec TaskSpecOf(std::string_view task) {
  if (IsTaskFilePath(task)) return ReadTaskFileSpec(std::string(task));
  if (!IsRegistered(task)) {
    const std::string shipped = ShippedTaskFile(task);
    if (!shipped.empty()) return ReadTaskFileSpec("builtin:" + shipped);
  }
  return FindTask(task).spec;  // throws listing the valid names
}

std::string CanonicalTaskReference(std::string_view task) {
  if (IsTaskFilePath(task)) {
    ReadTaskFileSpec(std::string(task));
    return std::string(task);
  }
  if (!IsRegistered(task) && !ShippedTaskFile(task).empty()) return Lower(task);
  return FindTask(task).spec.name;
}

std::string TaskContentHash(std::string_view task) {
  if (!IsTaskFilePath(task)) return "";
  const std::string path(task);
  const TaskSpec spec = ReadTaskFileSpec(path);
  const std::filesystem::path model = std::filesystem::path(path).parent_path() / spec.model_file;
  uint64_t h = 1469598103934665603ULL;  // FNV-1a 64
  for (const std::string& text : {ReadTextFile(path), std::string("\n--model--\n"), ReadTextFile(model.string())}) {
    for (unsigned char c : text) {
      h ^= c;
      h *= 1099511628211ULL;
    }
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void CheckTask(std::string_view task) { TaskModel::Load(task); }

std::shared_ptr<const TaskModel> TaskModel::FromModel(const TaskDefinition& def, ModelPtr model,
                                                      std::string source) {
  return FromRules(def.spec, model, def.make(*model), std::move(source), def.spec.name);
}

std::shared_ptr<const TaskModel> TaskModel::FromRules(TaskSpec spec, ModelPtr model, std::unique_ptr<Task> rules,
                                                      std::string source, std::string reference) {
  auto tm = std::shared_ptr<TaskModel>(new TaskModel());
  tm->spec_ = std::move(spec);
  tm->rules_ = std::move(rules);
  tm->model_ = std::move(model);
  tm->source_ = std::move(source);
  tm->reference_ = std::move(reference);
  return tm;
}

std::shared_ptr<const TaskModel> TaskModel::Load(std::string_view task_name,
                                                 const std::string& model_path) {
  if (IsTaskFilePath(task_name)) return LoadTaskFile(std::string(task_name), model_path);
  if (!IsRegistered(task_name)) {
    const std::string shipped = ShippedTaskFile(task_name);
    if (!shipped.empty()) return LoadTaskFile("builtin:" + shipped, model_path, Lower(task_name));
  }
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
