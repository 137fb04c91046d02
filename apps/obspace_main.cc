// The obspace command line: parse, validate, call the library.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>
#include <string>

#include "obspace/sim/model.h"
#include "obspace/sim/rollout.h"
#include "obspace/tasks/registry.h"

namespace {

using obspace::TaskModel;

int CmdTasks() {
  fmt::print("{:<26} {:<27} {:>7} {:>6} {:>4} {:>4} {:>10} {:>7} {:>9}\n", "task", "gym id",
             "obs_dim", "act_dim", "nq", "nv", "frame_skip", "dt", "max_steps");
  for (const obspace::TaskDefinition* def : obspace::RegisteredTasks()) {
    const auto tm = TaskModel::Load(def->spec.name);
    const mjModel& m = tm->model();
    fmt::print("{:<26} {:<27} {:>7} {:>7} {:>4} {:>4} {:>10} {:>7.3f} {:>9}\n", def->spec.name,
               def->spec.gym_id, tm->default_obs_dim(), tm->action_dim(), m.nq, m.nv,
               def->spec.frame_skip, tm->dt(), def->spec.max_episode_steps);
  }
  return 0;
}

int CmdRollout(const std::string& task, const std::string& model, int episodes, uint64_t seed) {
  if (episodes < 1) throw std::invalid_argument(fmt::format("--episodes={} must be >= 1", episodes));
  if (!model.empty() && task == "all") {
    throw std::invalid_argument("--model needs one --task (it replaces that task's built-in model)");
  }
  std::vector<std::string> names;
  if (task == "all") {
    for (const obspace::TaskDefinition* def : obspace::RegisteredTasks()) names.push_back(def->spec.name);
  } else {
    names.push_back(task);
  }
  // Resolve every task first so a bad name fails before any output.
  std::vector<std::shared_ptr<const TaskModel>> models;
  for (const std::string& name : names) models.push_back(TaskModel::Load(name, model));
  fmt::print("random-policy rollout: {} episode(s) per task, seed {}\n", episodes, seed);
  fmt::print("{:<26} {:>8} {:>18} {:>10} {:>6} {:>6} {:>8} {:>10}\n", "task", "episodes",
             "return mean+-std", "mean len", "term", "trunc", "unstable", "steps/s");
  for (const auto& tm : models) {
    const obspace::RolloutSummary s = obspace::RandomRollout(tm, episodes, seed);
    fmt::print("{:<26} {:>8} {:>9.2f} +-{:>7.2f} {:>10.1f} {:>6} {:>6} {:>8} {:>10.0f}\n", s.task,
               s.episodes, s.mean_return, s.std_return, s.mean_length, s.terminated, s.truncated,
               s.unstable, s.steps_per_second);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"obspace: find the observation space a deep-RL policy should see"};
  app.set_version_flag("--version", std::string("obspace 0.1.0 (MuJoCo ") +
                                        obspace::MujocoVersion() + ")");
  app.require_subcommand(1);

  auto* tasks = app.add_subcommand("tasks", "List the registered tasks with their dimensions");

  auto* rollout = app.add_subcommand("rollout", "Roll out a uniform random policy and summarize");
  std::string task = "all", model;
  int episodes = 5;
  uint64_t seed = 0;
  rollout->add_option("--task", task, "Task name or Gymnasium id, or 'all'")->capture_default_str();
  rollout->add_option("--model", model, "MJCF file replacing the task's built-in model");
  rollout->add_option("--episodes", episodes, "Episodes per task")->capture_default_str();
  rollout->add_option("--seed", seed, "Seed of the first episode")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    obspace::InstallMujocoHandlers();
    if (*tasks) return CmdTasks();
    if (*rollout) return CmdRollout(task, model, episodes, seed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "obspace: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
