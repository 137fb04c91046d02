#include "obspace/tasks/registry.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include "obspace/util/files.h"

#include "obspace/models/embedded.h"
#include "obspace/tasks/task_file.h"

namespace obspace {
namespace {

// The registry: the paper's four tasks, in this order. Each is its shipped
// task file, models/tasks/<name>.yaml (embedded with its model): one source
// of truth for its rules (docs/tasks.md).
constexpr const char* kRegistered[] = {"hopper", "walker2d", "half_cheetah", "inverted_double_pendulum"};

std::string RegisteredFile(std::string_view name) { return "builtin:tasks/" + std::string(name) + ".yaml"; }

// One row per registered task: the file's facts, and its rules for any model
// (TaskModel::FromModel). Built once, on first use.
std::span<const TaskDefinition* const> Definitions() {
  static const std::vector<std::unique_ptr<TaskDefinition>> defs = [] {
    std::vector<std::unique_ptr<TaskDefinition>> out;
    for (const char* name : kRegistered) {
      const std::string file = RegisteredFile(name);
      TaskSpec spec = ReadTaskFileSpec(file);
      spec.model_file = std::filesystem::path(spec.model_file).filename().string();  // the embedded model's name
      out.push_back(std::make_unique<TaskDefinition>(
          TaskDefinition{std::move(spec), [file](const mjModel& m) { return LoadTaskFileRules(file, m); }}));
    }
    return out;
  }();
  static const std::vector<const TaskDefinition*> ptrs = [] {
    std::vector<const TaskDefinition*> out;
    for (const auto& d : defs) out.push_back(d.get());
    return out;
  }();
  return ptrs;
}

// FNV-1a 64 of `text`, continuing from `h` (TaskContentHash, the task cache's keys).
constexpr uint64_t kFnvOffset = 1469598103934665603ULL;
uint64_t Fnv1a(std::string_view text, uint64_t h) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool IsRegisteredName(std::string_view name) {
  for (const char* t : kRegistered)
    if (name == t) return true;
  return false;
}

}  // namespace

std::span<const TaskDefinition* const> RegisteredTasks() { return Definitions(); }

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
  for (const char* t : kRegistered) {
    if (!out.empty()) out += ", ";
    out += t;
  }
  return out;
}

const TaskDefinition& FindTask(std::string_view name) {
  const std::string key = Lower(name);
  for (const TaskDefinition* t : Definitions()) {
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
  uint64_t h = kFnvOffset;
  for (const std::string& text : {ReadTextFile(path), std::string("\n--model--\n"), ReadTextFile(model.string())})
    h = Fnv1a(text, h);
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

namespace {

std::shared_ptr<const TaskModel> Compile(std::string_view task_name, const std::string& model_path) {
  if (IsTaskFilePath(task_name)) return LoadTaskFile(std::string(task_name), model_path);
  if (!IsRegistered(task_name)) {
    const std::string shipped = ShippedTaskFile(task_name);
    if (!shipped.empty()) return LoadTaskFile("builtin:" + shipped, model_path, Lower(task_name));
  }
  const std::string& name = FindTask(task_name).spec.name;
  return LoadTaskFile(RegisteredFile(name), model_path, name);
}

// FNV-1a 64 of a file's text ("" when it cannot be read: the load then fails
// and names it).
std::string FileHash(const std::string& path) {
  std::string text;
  try {
    text = ReadTextFile(path);
  } catch (const std::exception&) {
    return "";
  }
  return std::to_string(Fnv1a(text, kFnvOffset));
}

}  // namespace

std::shared_ptr<const TaskModel> TaskModel::Load(std::string_view task_name,
                                                 const std::string& model_path) {
  // A task is compiled once per process: a TaskModel is const and shared by
  // every Env, so the search's candidates, probes and evaluations reuse it.
  // Files are keyed by their content too, so an edited robot compiles again.
  std::string key;
  try {
    key = CanonicalTaskReference(task_name) + '\n' + model_path + '\n' + TaskContentHash(task_name);
  } catch (const std::exception&) {
    return Compile(task_name, model_path);  // a bad name or file: its own error
  }
  if (!model_path.empty()) key += '\n' + FileHash(model_path);
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const TaskModel>> cache;
  {
    const std::lock_guard<std::mutex> lock(mu);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  std::shared_ptr<const TaskModel> tm = Compile(task_name, model_path);
  const std::lock_guard<std::mutex> lock(mu);
  return cache.emplace(key, std::move(tm)).first->second;
}

}  // namespace obspace
