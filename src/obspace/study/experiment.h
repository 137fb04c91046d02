// Experiment files: a grid of tasks x observation spaces x seeds with shared
// training settings, expanded into trials with stable content-derived ids.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/robustness.h"
#include "obspace/search/search.h"

namespace obspace {

// The name of a space in the store and report with the critic's space when
// it has its own (asymmetric critic): "rs@realistic (critic gc,contact)".
inline std::string WithCritic(const std::string& space_label, const std::optional<SpaceSpec>& critic) {
  return critic ? space_label + " (critic " + critic->ToString() + ")" : space_label;
}

// One trial: a fully resolved training run.
struct Trial {
  std::string id;  // 16 hex digits of a hash of the resolved config: same content, same id
  TrainConfig config;
  std::string config_yaml;
  std::string label;  // space name in the store and report ("" = config.space's text), e.g. "search:default"
  std::string SpaceLabel() const { return label.empty() ? WithCritic(config.space.ToString(), config.critic_space) : label; }
};

// One search variant of an experiment file (`searches:`): Algorithm 1 with
// its settings, run for every task and seed; the space it selects is used by
// the `spaces:` entry "search:<name>".
struct SearchVariant {
  std::string name;
  std::map<std::string, int64_t> steps;  // K per task (after --scale); paper: 200k, 30k for IDP
  std::string metric = "all";            // all | half | test (the paper: all)
  std::string grouping = "semantic";     // semantic | random | custom (given `groups`)
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;  // custom groups: name -> channels
  SpaceSpec start = ParseSpaceSpec("rs");  // start space (the paper: RS)
  bool prune = true;                     // Algorithm 2 after each acceptance
  double dropout = 0.1;                  // Algorithm 2's input dropout (0 = the "no dropout" ablation)
  double threshold = 0.05;               // Algorithm 2's importance threshold
  int64_t probe_steps = 0;               // training steps of Algorithm 2's policy (0 = K)
  int probe_episodes = 10;               // evaluation episodes per probe score
  std::vector<uint64_t> seeds;           // default: the experiment's seeds
  // The fast mode (`race:`; search/search.h): empty = the paper's search.
  std::vector<RaceCheck> race;
  // The critics' space of every candidate (a fixed privileged critic while
  // the actor's space is searched); unset: each candidate's own space.
  std::optional<SpaceSpec> critic_space;
  // Candidate groups keep only the channels real hardware measures directly
  // (the channel table's hardware flag); the start space must be such too.
  bool hardware_only = false;
  // The method (search/one_run.h): paper (Algorithm 1), or a one-run method,
  // masked, saliency or gates, which trains one selector run of K steps on the start
  // plus every group (no race, no Algorithm 2, the critics see the actor's
  // space) and scores the groups on it.
  std::string method = "paper";
  double mask_rate = 0.5;            // masked: probability that a group is hidden in an episode
  double mask_margin = 0.0;          // masked: accept a gain only beyond this many paired standard errors
  double saliency_threshold = 0.25;  // saliency: keep a group whose actor saliency is at least this times the start's
  double gate_penalty = 0.1;         // gates: the input-layer group lasso's weight (lasso_penalty)
  double gate_threshold = 0.1;       // gates: keep a group whose column norm per input is at least this times the start's
  int64_t saliency_states = 4096;    // saliency: replay-buffer states the gradients are averaged over
  std::string saliency_reference = "start";  // saliency: relative to the start's, or the strongest block's
  // What each setting means, its default, range, flag and record: one
  // declaration each in study/search_settings.cc.
};

// One run of a search variant on one task and seed.
struct SearchJob {
  size_t variant = 0;     // index into Experiment::searches
  std::string task;
  uint64_t seed = 0;
  TrainConfig base;       // candidate training settings: total_steps = K, space = start
  std::string dir;        // folder relative to the experiment folder
};

// A trial whose space is the result of a search job (filled in after it).
struct PendingTrial {
  size_t job = 0;         // index into Experiment::search_jobs
  Trial proto;            // config with the placeholder space; label "search:<name>"
};

// A Dropout-Permutation study of one space (`probes:`): the paper's Figure 3,
// importance per dimension by dropout rate.
// Its settings are declared in study/probe_settings.cc (keys, flags,
// defaults, checks, docs); the defaults here are theirs.
struct ProbeSpec {
  std::string name;                 // e.g. "hopper_ours+x"
  TrainConfig base;                 // task, space, seed, total_steps = training steps per rate
  std::vector<double> dropouts = {0.1};
  int episodes = 10;                // evaluation episodes per score
  double threshold = 0.05;          // marks the channels Algorithm 2 would remove
  std::optional<Corruption> corruption;  // laid over every channel while testing; none: the space as trained
};

// A learning-curve figure of chosen spaces (one per task), e.g. a panel of
// the paper's Figure 5.
struct FigurePanel {
  std::string title;
  std::vector<std::string> spaces;  // labels as in the store ("rs", "search:metric_half")
};

// A parsed experiment file.
struct Experiment {
  std::string name;                 // `name:` (default: the file's stem)
  std::string source_yaml;          // the file as given
  double scale = 1.0;               // --scale applied to steps and frequencies
  std::vector<Trial> trials;        // task-major, then space, then seed
  std::vector<SearchVariant> searches;
  std::vector<SearchJob> search_jobs;  // variant-major, then task, then seed
  std::vector<PendingTrial> pending;   // trials of "search:<name>" spaces
  std::vector<FigurePanel> figures;    // extra figures of the report
  std::vector<ProbeSpec> probes;       // Figure 3 studies
  std::vector<int64_t> report_at;      // `report_at:` steps of the report's returns-at-steps table (scaled, sorted)
  // `reference:`: published curves the report draws in their task's figure
  // (the parity runs' reference), one per task at most.
  struct Reference {
    std::string task;  // canonical, as the trials' (CanonicalTaskReference)
    std::string label, source;
    std::vector<int64_t> steps;  // ascending, as published (not scaled)
    std::vector<double> mean, sd;
  };
  std::vector<Reference> references;
  // `robustness:`: each finished grid trial's policy under failing sensors
  // (study/robustness_stage.h); unset: no robustness stage.
  std::optional<RobustnessOptions> robustness;
};

// After the search stage: turns every pending trial into a trial on the
// space its search selected (`selected[i]` for search_jobs[i]).
void ResolvePendingTrials(Experiment& exp, const std::vector<SpaceSpec>& selected);

// Reads and expands an experiment file. Keys (each declared once, with its
// meaning, default and reader, in ExperimentKeyRows, experiment.cc):
//   name: fig1
//   tasks: [hopper, inverted_double_pendulum]        (names or Gymnasium ids)
//   spaces: [rs, oai, "ours@h2", {preset: rs, add: [z]}]
//   seeds: 10 | [0, 3, 7]
//   steps: 1e6 | {inverted_double_pendulum: 30000, default: 1e6}
//   sac_preset, eval_freq, eval_episodes, test_episodes, log_interval, checkpoint_freq: as train
//   set: {sac.learning_rate: 1e-3, ...}          (any train config key)
//   searches: {default: {steps: 2e5 | {task: K, default: K}, metric: all,
//              grouping: semantic, start: rs, prune: true, dropout: 0.1,
//              threshold: 0.05, probe_steps: 0, probe_episodes: 10, seeds: 10,
//              groups: {vel: [c1_dot, z], feet: [contact]},   (custom groups)
//              critic_space: gc, race: default}}   (fixed critic; the fast mode)
//             and "search:<name>" in `spaces` trains the space each seed's
//             search selected (the paper's Figures 4 and 5)
//   figures: [{title: "(a) metric", spaces: [search:all, search:half]}]
//   probes: [{task: hopper, space: ours+x, dropout: [0.3, 0.1, 0.05, 0.01],
//             steps: 200000, episodes: 10, threshold: 0.05, seed: 0}]
//   report_at: [100000, 200000]                   (the report's table of returns at these steps)
//   reference: {Hopper-v4: {label: "Tianshou SAC (10 seeds)", source: "where it comes from",
//               steps: [0, 5000, ...], mean: [...], sd: [...]}}   (published curves in the figures)
//   critic_spaces: [same, gc]                     (crossed with `spaces`; same = the actor's)
//   robustness: {corruptions: [dropout=0.5, delay=2, noise=0.1], episodes: 5,
//                per_channel: true, levels: true, seed: 12345}   (or `robustness: true`)
// `scale` (0 < scale <= 1) multiplies steps, eval_freq, log_interval,
// checkpoint_freq and learning_starts (each at least 1) for a quick look.
// Throws std::invalid_argument naming the file, the key and the bad value.
//
// `default_gemm` is the sac.gemm of trials whose file sets none: a folder's
// own (FolderGemm; "openblas" for folders made before 2026-12-19, so they
// continue with the kernel that trained them), else today's default.
inline const char* const kDefaultGemm = "onednn";
Experiment LoadExperiment(const std::string& path, double scale = 1.0, const std::string& default_gemm = kDefaultGemm);
Experiment ParseExperiment(const std::string& yaml_text, const std::string& name, double scale = 1.0,
                           const std::string& default_gemm = kDefaultGemm);

// The experiment `obspace search` runs, as values: one search variant named
// "search" with the given settings on one task and its seeds (no grid
// trials). SearchExperiment builds it without going through YAML; its
// source_yaml is SearchRecordYaml(request), the folder's record
// (search.yaml, the store's experiment text), which ParseExperiment reads
// back to the same experiment (tests/study/search_request_test.cc).
struct SearchRequest {
  std::string task;                 // as given: a name, Gymnasium id or task file
  std::vector<uint64_t> seeds = {0};
  std::string sac_preset = "sb3";
  KeyValues set;                    // train config keys of every candidate, in order (e.g. sac.gemm, critic_space)
  std::string steps = "200000";     // K, as given ("3e4" works)
  KeyValues settings;               // search settings by key (study/search_settings.cc), as given
  std::optional<SpaceSpec> start;   // the start space, parsed once by the caller; none: RS
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;  // custom groups: name -> channels
};
Experiment SearchExperiment(const SearchRequest& request, const std::string& default_gemm = kDefaultGemm);
std::string SearchRecordYaml(const SearchRequest& request);

// Stable trial id of a resolved config.
std::string TrialId(const std::string& config_yaml);

}  // namespace obspace
