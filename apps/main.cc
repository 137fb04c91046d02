// The obspace command line: parse, validate, call the command (apps/<command>.cc).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <deque>
#include <map>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "apps/commands.h"
#include "obspace/env/space_on_task.h"
#include "obspace/rl/config.h"
#include "obspace/rl/robustness.h"
#include "obspace/sim/model.h"
#include "obspace/study/executor.h"
#include "obspace/study/probe_settings.h"
#include "obspace/study/robustness_settings.h"
#include "obspace/config/values.h"
#include "obspace/study/search_settings.h"
#include "obspace/study/search_stage.h"
#include "obspace/report/experiment_report.h"
#include "obspace/study/store.h"
#include "obspace/util/files.h"
#include "obspace/util/provenance.h"
#include "obspace/search/search.h"
#ifdef OBSPACE_WITH_TORCH
#include "obspace/torch/torch_backend.h"
#endif

using namespace obspace::cli;  // NOLINT: the commands

namespace {

// Every --seed: an integer in 0..2^53 - 1, checked on the text (CLI11 would
// wrap "-3" to 2^64 - 3).
const CLI::Validator kSeedCheck(
    [](std::string& v) {
      try {
        v = std::to_string(obspace::ParseSeed("--seed", v));  // what CLI11 converts: "010" is 10, "2e5" 200000
        return std::string();
      } catch (const std::invalid_argument& e) {
        return std::string(e.what());
      }
    },
    "SEED");

// A step-count flag's text: a whole number of at least `least` steps.
void CheckStepsFlag(const char* flag, const std::string& text, int64_t least) {
  obspace::TrainConfig probe;
  bool ok = true;
  try {
    obspace::SetConfigValue(probe, "total_steps", text);
  } catch (const std::invalid_argument&) {
    ok = false;
  }
  if (!ok || probe.total_steps < least) {
    throw std::invalid_argument(fmt::format("{}='{}' must be a whole number of steps, e.g. 30000 or 3e4", flag, text));
  }
}

// Edit distance of two option names (insertions, deletions, substitutions).
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The subcommand the user was in (the last one parsed), or the app.
const CLI::App* ParsedCommand(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App* s) { return s->parsed(); })) return sub;
  return &app;
}

// One line for a CLI11 parse error, in the shape of obspace's own errors:
// the bad value, what would be valid, and "did you mean" for a near-miss
// flag.
std::string ParseErrorLine(const CLI::App& app, const CLI::ParseError& e) {
  const CLI::App* cmd = ParsedCommand(app);
  const std::string where = cmd == &app ? "obspace" : "obspace " + cmd->get_name();
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    // The first unexpected flag, against this command's flags.
    for (const std::string& extra : cmd->remaining()) {
      if (extra.rfind("--", 0) != 0) continue;
      const std::string name = extra.substr(2, extra.find('=') - 2);
      std::string best;
      size_t best_d = 3;
      for (const CLI::Option* opt : cmd->get_options()) {
        for (const std::string& l : opt->get_lnames()) {
          const size_t d = EditDistance(name, l);
          if (d < best_d || (l.rfind(name, 0) == 0 && best.empty())) best = l, best_d = std::min(d, best_d);
        }
      }
      return where + ": unknown flag '" + extra + "'" + (best.empty() ? "" : "; did you mean --" + best + "?") +
             " (" + where + " --help lists the flags)";
    }
    std::string extras;
    for (const std::string& x : cmd->remaining()) extras += (extras.empty() ? "" : " ") + x;
    return where + ": unexpected argument(s) '" + extras + "' (" + where + " --help lists the flags)";
  }
  if (dynamic_cast<const CLI::ConversionError*>(&e) != nullptr) {
    // CLI11: "Could not convert: --episodes = abc".
    const size_t colon = what.find(": "), eq = what.find(" = ");
    if (colon != std::string::npos && eq != std::string::npos && eq > colon) {
      const std::string flag = what.substr(colon + 2, eq - colon - 2), value = what.substr(eq + 3);
      std::string kind = "a value of the flag's type";
      if (const CLI::Option* opt = cmd->get_option_no_throw(flag)) {
        const std::string type = opt->get_type_name();
        if (type == "INT" || type == "UINT") kind = "an integer";
        if (type == "FLOAT") kind = "a number";
      }
      return where + ": " + flag + " '" + value + "' is not valid (valid: " + kind + ")";
    }
  }
  return where + ": " + what + " (" + where + " --help)";
}

}  // namespace

int main(int argc, char** argv) {
#ifdef OBSPACE_WITH_TORCH
  obspace::RegisterTorchBackend();
#endif
  CLI::App app{"obspace: find the observation space a deep-RL policy should see"};
  // The program's provenance line (version, the commit it was configured at,
  // MuJoCo, BLAS): what each trial it trains records.
  app.set_version_flag("--version", obspace::ProvenanceLine(obspace::CurrentProvenance()));
  app.require_subcommand(1);

  auto* tasks = app.add_subcommand("tasks", "List the registered tasks with their dimensions");
  auto* config_cmd = app.add_subcommand("config", "List the training config keys: type, default, valid values, meaning");
  bool cf_markdown = false;
  config_cmd->add_flag("--markdown", cf_markdown, "Print them as the Markdown table of docs/sac.md (with --search: of docs/search.md)");
  bool cf_search = false;
  config_cmd->add_flag("--search", cf_search, "The search settings instead: experiment files' searches.<name> keys and obspace search's flags");
  bool cf_probe = false;
  config_cmd->add_flag("--probe", cf_probe, "The probe settings instead: experiment files' probes entries and obspace probe's flags")
      ->excludes("--search");
  bool cf_robustness = false;
  config_cmd->add_flag("--robustness", cf_robustness,
                       "The robustness settings instead: experiment files' robustness: keys and obspace play --robustness's flags")
      ->excludes("--search")
      ->excludes("--probe");
  bool cf_experiment = false;
  config_cmd->add_flag("--experiment", cf_experiment,
                       "The experiment file's top-level keys instead (the grid: tasks, spaces, seeds, ...)")
      ->excludes("--search")
      ->excludes("--probe")
      ->excludes("--robustness");

  auto* rollout = app.add_subcommand("rollout", "Roll out a uniform random policy and summarize");
  std::string task = "all", model;
  int episodes = 5;
  uint64_t seed = 0;
  rollout->add_option("--task", task, "Task name, Gymnasium id or task file (.yaml), or 'all'")->capture_default_str();
  rollout->add_option("--model", model, "MJCF file replacing the task's built-in model");
  rollout->add_option("--episodes", episodes, "Episodes per task")->capture_default_str();
  rollout->add_option("--seed", seed, "Seed of the first episode")->transform(kSeedCheck)->capture_default_str();
  std::string ro_space = "oai", ro_space_file;
  int ro_history = 0;
  rollout->add_option("--space", ro_space, "Observation space: preset or channel list")->capture_default_str();
  rollout->add_option("--space-file", ro_space_file, "YAML file with a space (overrides --space)");
  rollout->add_option("--history", ro_history, "History length N (0 = as in the space, at most 64)");

  auto* channels = app.add_subcommand("channels", "Print the channel table on a task, and the presets");
  std::string ch_task = "hopper";
  channels->add_option("--task", ch_task, "Task name, Gymnasium id or task file (.yaml)")->capture_default_str();
  bool ch_markdown = false, ch_check = false;
  int ch_steps = 2000;
  uint64_t ch_seed = 0;
  channels->add_flag("--check", ch_check,
                     "Roll out random actions and flag every dimension that is constant, non-finite or outside its bounds");
  channels->add_option("--steps", ch_steps, "Random-action env steps of --check")->capture_default_str();
  channels->add_option("--seed", ch_seed, "Seed of --check")->transform(kSeedCheck)->capture_default_str();
  channels->add_flag("--markdown", ch_markdown, "Print the table (no task) as Markdown, as in docs/observations.md");

  auto* space_cmd = app.add_subcommand("space", "Print an observation space's layout (and observations)");
  std::string sp_task = "hopper", sp_text = "ours", sp_file;
  int sp_history = 0, sp_rollout = 0;
  uint64_t sp_seed = 0;
  space_cmd->add_option("--task", sp_task, "Task name, Gymnasium id or task file (.yaml)")->capture_default_str();
  space_cmd->add_option("--space", sp_text, "Preset (rs, gc, mc, oai, rs+c, rs+cp, ours, ours+x) or channel list")
      ->capture_default_str();
  space_cmd->add_option("--space-file", sp_file, "YAML file with a space (overrides --space)");
  space_cmd->add_option("--history", sp_history, "History length N (o_t..o_{t-N+1}, a_{t-1}..)");
  space_cmd->add_option("--rollout", sp_rollout, "Print this many observations of a random rollout");
  space_cmd->add_option("--seed", sp_seed, "Seed of the rollout")->transform(kSeedCheck)->capture_default_str();

  auto* train = app.add_subcommand("train", "Train one SAC agent");
  std::string tr_config, tr_run, tr_task, tr_space, tr_steps, tr_seed, tr_preset, tr_backend;
  std::vector<std::string> tr_sets;
  bool tr_resume = false;
  train->add_option("--task", tr_task, "Task name, Gymnasium id or task file (.yaml) (default hopper)");
  train->add_option("--space", tr_space, "Observation space (default oai)");
  std::string tr_critic;
  train->add_option("--critic-space", tr_critic,
                    "The critics' own observation space (asymmetric actor-critic, e.g. gc: the privileged state; "
                    "default same: the actor's)");
  train->add_option("--steps", tr_steps, "Total env steps, e.g. 1e6 (default 1e6)");
  train->add_option("--seed", tr_seed, "Seed (default 0)");
  train->add_option("--sac", tr_preset, "SAC preset: sb3 (default), sb3-zoo, paper");
  train->add_option("--backend", tr_backend, "Learner backend: fused (default) or torch");
  train->add_option("--config", tr_config, "YAML config file (keys as in config.yaml of a run)");
  train->add_option("--set", tr_sets, "Override key=value, e.g. --set sac.learning_rate=1e-3 (repeatable)");
  train->add_option("--run", tr_run, "Run folder (default runs/<task>-<space>-s<seed>)");
  train->add_flag("--resume", tr_resume, "Continue the run folder's checkpoint");
  bool tr_wait = false;
  train->add_flag("--wait", tr_wait, "If another process uses the run folder, wait for it instead of failing");

  auto* play = app.add_subcommand("play", "Roll out a trained policy deterministically and print returns");
  std::string pl_run;
  int pl_episodes = 5;
  uint64_t pl_seed = 12345;
  play->add_option("--run", pl_run, "Run folder written by obspace train")->required();
  play->add_option("--episodes", pl_episodes, "Episodes")->capture_default_str();
  play->add_option("--seed", pl_seed, "Seed of the first episode")->transform(kSeedCheck)->capture_default_str();
  bool pl_robust = false;
  std::vector<std::string> pl_corruptions;
  play->add_flag("--robustness", pl_robust,
                 "Evaluate under each corruption on each channel and on all (table + <run>/robustness.csv)");
  // --robustness's settings, from their one declaration
  // (study/robustness_settings.cc); play's --episodes and --seed serve both.
  struct RobustnessFlag {
    const obspace::RobustnessSetting* setting;
    bool off = false;
  };
  std::deque<RobustnessFlag> pl_flags;
  for (const obspace::RobustnessSetting& st : obspace::RobustnessSettings()) {
    const std::string key = st.key;
    if (st.flag == nullptr || key == "episodes" || key == "seed") continue;
    if (key == "corruptions") {
      play->add_option(st.flag, pl_corruptions, fmt::format("--robustness: {} (default {})", st.doc, st.default_text));
      continue;
    }
    RobustnessFlag& f = pl_flags.emplace_back(RobustnessFlag{&st});
    play->add_flag(st.flag, f.off, fmt::format("--robustness: sets {} false; {}: {} (default {})", st.key, st.key, st.doc,
                                               st.default_text));
  }

  auto* deploy = app.add_subcommand(
      "deploy", "Write a trained policy as policy.onnx, policy.c/.h and layout.json (its observation contract)");
  std::string dp_dir, dp_out, dp_name;
  bool dp_verify = false;
  int dp_episodes = 3;
  uint64_t dp_seed = 0;
  deploy->add_option("folder", dp_dir, "Run folder (obspace train), trial folder, or search folder")->required();
  deploy->add_option("--out", dp_out, "Folder to write (default <policy folder>/deploy)");
  deploy->add_option("--name", dp_name, "Prefix of the C functions, e.g. hopper -> hopper_act (default: the task)");
  deploy->add_flag("--verify", dp_verify,
                   "Check that the C code, the ONNX model and obspace's policy give the same actions");
  deploy->add_option("--episodes", dp_episodes, "Episodes recorded for --verify")->capture_default_str();
  deploy->add_option("--seed", dp_seed, "Seed of the first --verify episode")->transform(kSeedCheck)->capture_default_str();

  PlayVideo pl_video;
  bool pl_no_caption = false;
  play->add_option("--video", pl_video.path, "Write the episodes as a video: .mp4 (H.264), .webm or .gif");
  play->add_option("--frames", pl_video.frames_dir, "Write every frame as a PNG into this folder");
  play->add_option("--fps", pl_video.fps, "Frames per second of the video (default: the control rate, 1 / dt)");
  play->add_option("--width", pl_video.width, "Frame width in pixels")->capture_default_str();
  play->add_option("--height", pl_video.height, "Frame height in pixels")->capture_default_str();
  play->add_option("--camera", pl_video.camera, "A camera of the model by name (default: one tracking the robot)");
  play->add_flag("--no-caption", pl_no_caption, "No episode, step and return in the frame's corner");

  auto* run_cmd = app.add_subcommand("run", "Run an experiment file (local pool, or MPI under mpirun)");
  std::string run_file, run_out;
  double run_scale = 1.0;
  int run_jobs = 0, run_lockstep = 1;
  bool run_dry = false, run_no_report = false;
  run_cmd->add_option("experiment", run_file, "Experiment YAML (see experiments/)")->required();
  run_cmd->add_option("--scale", run_scale, "Shorten every run by this factor in (0, 1]")->capture_default_str();
  run_cmd->add_option("--jobs", run_jobs, "Parallel trials (default: one per core)");
  run_cmd->add_option("--lockstep", run_lockstep,
                      "Train up to N compatible grid trials per pool slot in lockstep, one process each (local pool)")
      ->capture_default_str();
  run_cmd->add_option("--out", run_out, "Experiment folder (default runs/<name>[-scale<F>])");
  run_cmd->add_flag("--dry-run", run_dry, "List the trials and exit");
  run_cmd->add_flag("--no-report", run_no_report, "Do not write the report at the end");
  bool run_wait = false;
  run_cmd->add_flag("--wait", run_wait, "If another process uses the experiment folder, wait for it instead of failing");

  auto* trial_cmd = app.add_subcommand("trial", "Internal: run one trial of an experiment folder");
  std::string tc_dir;
  std::vector<std::string> tc_id;
  trial_cmd->add_option("--exp-dir", tc_dir)->required();
  trial_cmd->add_option("--id", tc_id)->required();
  trial_cmd->group("");

  auto* probe_job_cmd = app.add_subcommand("probe-job", "Internal: run one probe of a search stage");
  std::string pj_dir;
  probe_job_cmd->add_option("--dir", pj_dir)->required();
  probe_job_cmd->group("");

  auto* report_cmd = app.add_subcommand("report", "Write figures, tables and report.html of an experiment folder");
  std::string rep_dir;
  report_cmd->add_option("exp_dir", rep_dir, "Experiment folder (made by obspace run)")->required();
  bool rep_no_clips = false;
  report_cmd->add_flag("--no-clips", rep_no_clips,
                       "No videos of each space's best policy (made only where trial folders keep their policies)");

  auto* export_cmd = app.add_subcommand("export", "Export an experiment's store as flat CSV files");
  std::string exp_dir_arg, exp_out;
  bool exp_csv = true;
  export_cmd->add_option("exp_dir", exp_dir_arg, "Experiment folder")->required();
  export_cmd->add_flag("--csv", exp_csv, "CSV (the only format)");
  export_cmd->add_option("--out", exp_out, "Output folder (default <exp_dir>/csv)");

  auto* probe_cmd = app.add_subcommand("probe", "Dropout-Permutation test (Algorithm 2): importance of each channel");
  std::string pb_preset = "paper", pb_out;
  std::vector<std::string> pb_sets;
  // Every probe setting's flag, from its one declaration
  // (study/probe_settings.cc): its help, default and check come from there.
  struct ProbeFlag {
    const obspace::ProbeSetting* setting;
    CLI::Option* option;
    std::string text;
  };
  std::deque<ProbeFlag> pb_flags;
  for (const obspace::ProbeSetting& st : obspace::ProbeSettings()) {
    if (st.flag == nullptr) continue;
    ProbeFlag& f = pb_flags.emplace_back(ProbeFlag{&st, nullptr, st.default_text});
    f.option = probe_cmd->add_option(st.flag, f.text, fmt::format("{} (default {})", st.doc, st.default_text));
    if (std::string(st.key) == "seed") f.option->transform(kSeedCheck);
  }
  probe_cmd->add_option("--sac", pb_preset, "SAC preset")->capture_default_str();
  probe_cmd->add_option("--set", pb_sets, "Training override key=value (repeatable)");
  probe_cmd->add_option("--out", pb_out, "Output folder");
  bool pb_dry = false;
  probe_cmd->add_flag("--dry-run", pb_dry, "Say what it would train and how long it would take, then exit");

  auto* search_cmd = app.add_subcommand("search", "Observation-space search (Algorithm 1) from RS");
  std::string se_task = "inverted_double_pendulum", se_steps = "30000", se_preset = "paper", se_out;
  uint64_t se_seed = 0;
  std::vector<std::string> se_sets;
  search_cmd->add_option("--task", se_task, "Task name or task file (.yaml)")->capture_default_str();
  std::string se_start = "rs";
  search_cmd->add_option("--start", se_start,
                         "Start space (the paper: rs); with @realistic the search trains every candidate on "
                         "corrupted sensors (docs/observations.md)")->capture_default_str();
  search_cmd->add_option("--steps", se_steps, "K: training steps per candidate (paper: 200k, 30k for IDP)")->capture_default_str();
  std::vector<std::string> se_groups;
  search_cmd->add_option("--group", se_groups, "Custom candidate group NAME=ch1,ch2 (repeatable; replaces --grouping)");
  // Every scalar search setting's flag, from its one declaration
  // (study/search_settings.cc): its help, default and check come from there.
  struct SettingFlag {
    const obspace::SearchSetting* setting;
    CLI::Option* option;
    std::string text;
    bool on = false;
  };
  std::deque<SettingFlag> se_flags;
  for (const obspace::SearchSetting& st : obspace::SearchSettings()) {
    if (!st.set || st.flag == nullptr) continue;
    SettingFlag& f = se_flags.emplace_back(SettingFlag{&st, nullptr, ""});
    const bool negated = std::string(st.flag).rfind("--no-", 0) == 0;
    const std::string help =
        negated ? fmt::format("Sets {} false; {}: {} (default {})", st.key, st.key, st.doc, st.default_text)
                : fmt::format("{}{}{} (default {})", *st.method ? st.method : "", *st.method ? ": " : "", st.doc,
                              st.default_text);
    if (std::string(st.type) == "bool") {
      f.option = search_cmd->add_flag(st.flag, f.on, help);
    } else {
      f.option = search_cmd->add_option(st.flag, f.text, help);
    }
  }
  search_cmd->add_option("--seed", se_seed, "Seed (proposal order and training)")->transform(kSeedCheck)->capture_default_str();
  search_cmd->add_option("--sac", se_preset, "SAC preset")->capture_default_str();
  search_cmd->add_option("--set", se_sets, "Training override key=value (repeatable)");
  bool se_fast = false;
  search_cmd->add_flag("--fast", se_fast, "The fast mode with the default race (--race default)");
  std::string se_critic;
  search_cmd->add_option("--critic-space", se_critic,
                         "A fixed critic space for every candidate (e.g. gc: a privileged critic while the actor's "
                         "space is searched; default same: each candidate's own)");
  search_cmd->add_option("--out", se_out, "Search folder (a rerun resumes it)");
  bool se_dry = false;
  search_cmd->add_flag("--dry-run", se_dry,
                       "Say how many trainings the search can take and how long, then exit (nothing written)");
  bool se_wait = false;
  search_cmd->add_flag("--wait", se_wait, "If another process uses the search folder, wait for it instead of failing");
  int se_seeds = 1, se_jobs = 0;
  search_cmd->add_option("--seeds", se_seeds, "Search seeds 0..N-1 (side by side) and write Table 3")->capture_default_str();
  search_cmd->add_option("--jobs", se_jobs, "Parallel trainings (default: one per core)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print as CLI11 does; a bad flag is one line.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "obspace: error: %s\n", ParseErrorLine(app, e).c_str());
    return e.get_exit_code();
  }
  try {
    obspace::InstallMujocoHandlers();
    if (*tasks) return CmdTasks();
    if (*config_cmd) return CmdConfig(cf_markdown, cf_search, cf_probe, cf_robustness, cf_experiment);
    if (*rollout) {
      CheckHistoryFlag(ro_history);
      return CmdRollout(task, model, ResolveSpace(ro_space, ro_space_file, ro_history, task), episodes, seed);
    }
    if (*channels) return CmdChannels(ch_task, ch_markdown, ch_check, ch_steps, ch_seed);
    if (*train) {
      RejectEmptyValues(*train);
      obspace::KeyValues flags;
      if (!tr_task.empty()) flags.emplace_back("task", tr_task);
      if (!tr_space.empty()) flags.emplace_back("space", tr_space);
      if (!tr_critic.empty()) flags.emplace_back("critic_space", tr_critic);
      if (!tr_steps.empty()) CheckStepsFlag("--steps", tr_steps, 1);
      if (!tr_steps.empty()) flags.emplace_back("total_steps", tr_steps);
      if (!tr_seed.empty()) flags.emplace_back("seed", tr_seed);
      if (!tr_preset.empty()) flags.emplace_back("sac_preset", tr_preset);
      if (!tr_backend.empty()) flags.emplace_back("sac.backend", tr_backend);
      return CmdTrain(tr_config, tr_sets, flags, tr_run, tr_resume, tr_wait);
    }
    if (*deploy) {
      RejectEmptyValues(*deploy);
      return CmdDeploy(dp_dir, dp_out, dp_name, dp_verify, dp_episodes, dp_seed);
    }
    if (*play) {
      pl_video.caption = !pl_no_caption;
      if (pl_robust && (!pl_video.path.empty() || !pl_video.frames_dir.empty()))
        throw std::invalid_argument("--video and --frames record plain episodes; leave out --robustness");
      obspace::KeyValues pl_settings;
      for (const RobustnessFlag& f : pl_flags)
        if (f.off) pl_settings.emplace_back(f.setting->key, "false");
      if (!pl_robust && (!pl_settings.empty() || !pl_corruptions.empty())) {
        throw std::invalid_argument(fmt::format("{} is a setting of --robustness; add --robustness or leave it out",
                                                pl_corruptions.empty() ? obspace::FindRobustnessSetting(pl_settings[0].first)->flag
                                                                       : "--corruption"));
      }
      return CmdPlay(pl_run, pl_episodes, pl_seed, pl_robust, pl_corruptions, pl_video, pl_settings);
    }
    if (*run_cmd) {
      RejectEmptyValues(*run_cmd);
      if (run_cmd->count("--jobs") && (run_jobs < 1 || run_jobs > 1024))
        throw std::invalid_argument(fmt::format("--jobs={} must be in 1..1024 (leave it out for one per core)", run_jobs));
      if (run_lockstep < 1 || run_lockstep > 64)
        throw std::invalid_argument(fmt::format("--lockstep={} must be in 1..64 (1 = off)", run_lockstep));
      return CmdRun(run_file, run_scale, run_jobs, run_lockstep, run_dry, run_out, run_no_report, run_wait);
    }
    if (*trial_cmd) return obspace::RunTrialChild(tc_dir, tc_id);
    if (*probe_cmd) {
      RejectEmptyValues(*probe_cmd);
      // The settings as the table parses and checks them, each error naming its flag.
      std::map<std::string, std::string> given;
      obspace::ProbeSpec probe;
      for (const ProbeFlag& f : pb_flags) {
        given[f.setting->key] = f.text;
        if (!f.setting->set) continue;
        try {
          f.setting->set(probe, f.text);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(obspace::config::AsFlagError(f.setting->key, f.setting->flag, e.what()));
        }
      }
      probe.base = SearchBaseConfig(given.at("task"), pb_preset, given.at("steps"), pb_sets);
      probe.base.seed = obspace::ParseSeed("--seed", given.at("seed"));
      probe.base.space = obspace::ParseSpaceOnTask(given.at("space"), probe.base.task);
      return CmdProbe(probe, pb_out, pb_dry);
    }
    if (*search_cmd) {
      if (se_seeds < 1 || se_seeds > 1000) throw std::invalid_argument(fmt::format("--seeds={} must be in 1..1000", se_seeds));
      RejectEmptyValues(*search_cmd);
      if (search_cmd->count("--jobs") && (se_jobs < 1 || se_jobs > 1024))
        throw std::invalid_argument(fmt::format("--jobs={} must be in 1..1024 (leave it out for one per core)", se_jobs));
      CheckStepsFlag("--steps", se_steps, 1);
      if (!se_critic.empty()) se_sets.push_back("critic_space=" + se_critic);
      std::vector<uint64_t> seeds;
      if (se_seeds > 1) {
        for (int i = 0; i < se_seeds; ++i) seeds.push_back(static_cast<uint64_t>(i));
      } else {
        seeds.push_back(se_seed);
      }
      // The settings given, as the experiment file's keys (checked there
      // and, for the flag's own message, in CmdSearch).
      obspace::KeyValues settings;
      for (const auto& f : se_flags) {
        if (f.option->count() == 0) continue;
        const std::string flag = f.setting->flag;
        const bool negated = flag.rfind("--no-", 0) == 0;
        settings.emplace_back(f.setting->key, std::string(f.setting->type) == "bool" ? (negated ? "false" : "true") : f.text);
      }
      const bool race_given = std::any_of(settings.begin(), settings.end(), [](const auto& kv) { return kv.first == "race"; });
      if (se_fast && !race_given) settings.emplace_back("race", "default");
      return CmdSearch(se_task, se_steps, se_preset, se_sets, seeds, settings, se_groups, se_jobs, se_out, se_wait,
                       se_start, se_dry);
    }
    if (*probe_job_cmd) return obspace::RunProbeChild(pj_dir);
    if (*report_cmd) {
      fmt::print("report: {}\n", obspace::WriteExperimentReport(rep_dir, !rep_no_clips));
      return 0;
    }
    if (*export_cmd) {
      const std::string name = obspace::ExperimentNameOf(exp_dir_arg);
      if (exp_out.empty()) {
        // The default folder is inside the experiment's: not written through a symlink out of it.
        exp_out = exp_dir_arg + "/csv";
        obspace::MakeDirInside(exp_dir_arg, exp_out);
      }
      auto store = obspace::ResultStore::Open(obspace::StorePath(exp_dir_arg), obspace::ResultStore::Mode::kExisting);
      try {
        store->ExportCsv(name, exp_out);
      } catch (const std::invalid_argument&) {
        // A folder of `obspace search` holds only the search's candidates.
        store->ExportCsv(name + ".search", exp_out);
      }
      fmt::print("wrote {}/trials.csv, evaluations.csv, episodes.csv\n", exp_out);
      return 0;
    }
    if (*space_cmd) {
      CheckHistoryFlag(sp_history);
      return CmdSpace(sp_task, ResolveSpace(sp_text, sp_file, sp_history, sp_task), sp_rollout, sp_seed);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "obspace: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
