// The obspace CLI's commands, one file each under apps/; main.cc parses the
// command line and calls them. Each returns the process's exit code and
// throws std::exception subclasses for errors (main prints one line).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/rl/config.h"
#include "obspace/search/probe.h"
#include "obspace/study/experiment.h"

namespace CLI {
class App;
}

namespace obspace::cli {

int CmdTasks();

// Lists the training config keys (--markdown: the table of docs/sac.md).
int CmdConfig(bool markdown, bool search = false, bool probe = false, bool robustness = false,
              bool experiment = false);

int CmdRollout(const std::string& task, const std::string& model, const obspace::SpaceSpec& spec,
               int episodes, uint64_t seed);

int CmdChannels(const std::string& task, bool markdown, bool check, int steps, uint64_t seed);

// --space text or --space-file YAML, plus --history.
obspace::SpaceSpec ResolveSpace(const std::string& text, const std::string& file, int history, const std::string& task);

int CmdSpace(const std::string& task, const obspace::SpaceSpec& spec, int rollout, uint64_t seed);

// The key=value pairs of a YAML config file (refusing duplicate keys); a
// run's config.yaml gets back the keys it leaves out at their stored value
// (sac.gemm=openblas), with a note for those `given_later` does not set.
obspace::KeyValues ReadConfigFile(const std::string& config_file, const obspace::KeyValues& given_later);

// A config as the key=value pairs of its config.yaml.
obspace::KeyValues FlatConfig(const obspace::TrainConfig& c);

// Keys whose values differ between two configs, as "key: old -> new".
std::vector<std::string> ChangedKeys(const obspace::TrainConfig& a, const obspace::TrainConfig& b);

int CmdTrain(const std::string& config_file, const std::vector<std::string>& sets, const obspace::KeyValues& flags,
             std::string run_dir, bool resume, bool wait);

// What `play --video` / `--frames` record (nothing when both are empty).
struct PlayVideo {
  std::string path;        // .mp4, .webm or .gif
  std::string frames_dir;  // a folder of PNGs
  double fps = 0;          // 0: the control rate 1 / dt
  int width = 480, height = 360;
  std::string camera;      // "" = tracking camera
  bool caption = true;     // episode, step and return in the corner
};

// `robustness_settings`: further settings of --robustness as the keys of
// study/robustness_settings.cc (its corruptions, episodes and seed come
// from the arguments before).
int CmdPlay(const std::string& run_dir, int episodes, uint64_t seed, bool robustness = false,
            const std::vector<std::string>& corruptions = {}, const PlayVideo& video = {},
            const obspace::KeyValues& robustness_settings = {});

// Writes a policy's deployment (policy.onnx, policy.h / policy.c, layout.json)
// into `out` (default <dir>/deploy: the folder named, also for a search); with `verify`, the parity
// check over `episodes` episodes (exit 1 when it misses 1e-5).
int CmdDeploy(const std::string& dir, std::string out, std::string name, bool verify, int episodes, uint64_t seed);

int CmdRun(const std::string& file, double scale, int jobs, int lockstep, bool dry_run, std::string out, bool no_report,
           bool wait);

// Base training config of search / probe from the common flags.
obspace::TrainConfig SearchBaseConfig(const std::string& task, const std::string& preset, const std::string& steps,
                                      const std::vector<std::string>& sets);

// `obspace probe`: Algorithm 2 on probe.base.space, one dropout policy per
// rate, its settings as study/probe_settings.cc declares them.
int CmdProbe(const obspace::ProbeSpec& probe, std::string out, bool dry_run = false);

// `obspace search`: one search variant as a small experiment in the folder
// `out` (candidates in its store, run by the local pool; resumable), then
// Table 3 over the seeds.
// `obspace search`: the search's settings as the experiment file's keys
// (study/search_settings.h; only those given: the rest keep their
// defaults), and the flags that are not search settings.
int CmdSearch(const std::string& task, const std::string& steps, const std::string& preset,
              const std::vector<std::string>& sets, const std::vector<uint64_t>& seeds,
              const obspace::KeyValues& settings, const std::vector<std::string>& groups, int jobs, std::string out,
              bool wait, const std::string& start = "rs", bool dry_run = false);

std::string SelfExe();

// --history N of rollout and space: 0 (as in the space) up to kMaxHistory.
void CheckHistoryFlag(int history);

// An option given with an empty value (--steps "") is an error, not the default.
void RejectEmptyValues(const CLI::App& cmd);

// Refuses a backend this program does not have, before anything is written.
void RequireBackend(const obspace::TrainConfig& c);
// Loads each config's task (a task file fully: its reward terms, presets,
// groups) and builds its spaces on it, so that a bad task or space is
// refused before any folder is made. Tasks are loaded once each.
void CheckBuilds(const std::vector<const obspace::TrainConfig*>& configs);

// Dry runs: what training `configs` costs on this machine. Each distinct
// (task, space, network, batch, kernel) is calibrated once: 500 env steps
// with random actions and 40 SAC updates on a random minibatch, timed in the
// thread's CPU time (what a free core takes, whatever else runs); a trial's seconds are its env steps at the
// env's rate plus its updates at the learner's (evaluations not counted).
struct CostEstimate {
  int64_t env_steps = 0;
  double core_seconds = 0.0;
};
CostEstimate EstimateTrainingCost(const std::vector<const obspace::TrainConfig*>& configs);
// "10.9M env steps, about 20.3 core-hours: 10.2 h on 2 jobs (calibrated here: ...)".
std::string CostLine(const CostEstimate& c, int jobs);

}  // namespace obspace::cli
