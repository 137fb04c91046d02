#include "obspace/study/search_stage.h"

#include "obspace/obs/channel.h"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "obspace/rl/runtime.h"
#include "obspace/rl/learner.h"
#include "obspace/search/one_run.h"
#include "obspace/search/sac_trainer.h"
#include "obspace/study/same_runs.h"
#include "obspace/study/search_journal.h"
#include "obspace/study/search_settings.h"
#include "obspace/study/stage_context.h"
#include "obspace/study/store.h"
#include "obspace/study/trial_runner.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/files.h"
#include "obspace/util/process.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

double Pick(const Scores& s, ScoreMetric m) {
  return m == ScoreMetric::kAll ? s.all : (m == ScoreMetric::kHalf ? s.half : s.test);
}

// Candidates of one search job as trials of the store, run by the shared pool.
class StudyTrainer final : public Trainer {
 public:
  StudyTrainer(StageContext& ctx, const SearchJob& job, const SearchVariant& v, std::string tag)
      : ctx_(ctx), job_(job), v_(v), tag_(std::move(tag)) {}
  ~StudyTrainer() override {
    {
      std::lock_guard lock(mu_);
      wanted_.clear();
    }
    ctx_.slots->Poke();  // waiters for a slot see that they are not wanted
    for (auto& [id, f] : inflight_) f.wait();
  }

  double TrainAndScore(const SpaceSpec& space, uint64_t seed, ScoreMetric metric) override {
    return Pick(Run(MakeTrial(space, seed, nullptr), metric), metric);
  }

  RaceOutcome TrainAndRace(const SpaceSpec& space, uint64_t seed, ScoreMetric metric, const RaceLimits& limits) override {
    const Trial t = MakeTrial(space, seed, &limits);
    const Scores s = Run(t, metric);
    std::vector<EpisodeRecord> eps;
    {
      std::lock_guard lock(ctx_.store_mu);
      eps = ctx_.store->Episodes(t.id);
    }
    return RaceOutcome{Pick(s, metric), RaceRunning(eps, limits)};
  }

  void PrefetchRacing(const std::vector<SpaceSpec>& spaces, uint64_t seed, ScoreMetric /*metric*/,
                      const RaceLimits& limits) override {
    Start(spaces, seed, &limits);
  }

  void Prefetch(const std::vector<SpaceSpec>& spaces, uint64_t seed, ScoreMetric /*metric*/) override {
    Start(spaces, seed, nullptr);
  }

 private:
  // The scores of trial `t`: from the store, a running prefetch, or trained now.
  Scores Run(const Trial& t, ScoreMetric metric) {
    // A held-back part of a round (Announce): announced now, from `t` on.
    std::vector<Trial> rest;
    {
      std::lock_guard lock(mu_);
      const auto d = std::find_if(deferred_.begin(), deferred_.end(), [&](const Trial& x) { return x.id == t.id; });
      if (d != deferred_.end()) rest.assign(d, deferred_.end());
    }
    if (!rest.empty()) Announce(std::move(rest));
    for (;;) {
      std::shared_future<std::optional<Scores>> f;
      {
        std::lock_guard lock(mu_);
        wanted_.insert(t.id);
        auto it = inflight_.find(t.id);
        if (it == inflight_.end()) it = inflight_.emplace(t.id, Launch(t, 0)).first;
        f = it->second;
      }
      const std::optional<Scores> s = f.get();  // rethrows a failed candidate
      if (s) {
        const double score = Pick(*s, metric);
        ctx_.Print(fmt::format("[{}]   candidate {}: {} {:.2f} (all {:.1f}, half {:.1f}, test {:.1f})", tag_,
                               t.config.space.ToString(), ScoreMetricName(metric), score, s->all, s->half, s->test));
        return *s;
      }
      std::lock_guard lock(mu_);  // dropped before it started: run it now
      inflight_.erase(t.id);
    }
  }

  void Start(const std::vector<SpaceSpec>& spaces, uint64_t seed, const RaceLimits* limits) {
    std::vector<Trial> trials;
    for (const SpaceSpec& sp : spaces) trials.push_back(MakeTrial(sp, seed, limits));
    Announce(std::move(trials));
  }

  // Makes `trials` (a round, in proposal order) the wanted ones and starts
  // them in the pool's free slots, the first before the others. When the
  // first one's result is in the store already (a resumed search, the other
  // mode's twin), the search decides it at once and may accept it, which
  // ends the round: the others are then held back until the search asks for
  // one of them, so that no free slot starts a candidate of a round that is
  // over in the moment before the search withdraws it.
  void Announce(std::vector<Trial> trials) {
    const bool first_known = !trials.empty() && StoredScores(trials.front(), /*count=*/false).has_value();
    {
      std::lock_guard lock(mu_);
      wanted_.clear();
      deferred_.clear();
      for (size_t i = 0; i < trials.size(); ++i) {
        if (first_known && i > 0) {
          deferred_.push_back(trials[i]);
          continue;
        }
        wanted_.insert(trials[i].id);
        auto it = inflight_.find(trials[i].id);
        if (it != inflight_.end() && DroppedUnstarted(it->second)) {
          inflight_.erase(it);  // dropped with an earlier round: this round wants it again
          it = inflight_.end();
        }
        if (it == inflight_.end()) inflight_.emplace(trials[i].id, Launch(trials[i], static_cast<int64_t>(i)));
      }
    }
    ctx_.slots->Poke();  // the earlier round's waiters for a slot drop out
  }

  // Whether a launch ended without starting (its round was withdrawn first).
  static bool DroppedUnstarted(const std::shared_future<std::optional<Scores>>& f) {
    if (f.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
    try {
      return !f.get().has_value();
    } catch (const std::exception&) {
      return false;  // a failed run: Run() reports it when the search asks
    }
  }

 public:
  ProbeResult Probe(const SpaceSpec& space, uint64_t seed) override {
    TrainConfig cfg = job_.base;
    cfg.space = space;
    cfg.seed = seed;
    cfg.total_steps = v_.probe_steps > 0 ? v_.probe_steps : job_.base.total_steps;
    ProbeOptions popt;
    popt.episodes = v_.probe_episodes;
    popt.threshold = v_.threshold;
    const ProbeResult r = RunProbeRequest(ctx_, cfg, v_.dropout, popt, tag_);
    std::string line = fmt::format("[{}]   probe: base {:.1f}", tag_, r.base_score);
    for (const ChannelImportance& c : r.channels) line += fmt::format(" | {} {:+.3f}", c.channel, c.importance);
    ctx_.Print(line);
    return r;
  }

 private:
  // A candidate's trial; racing under `limits` (its stop_below is part of
  // the id: a stopped run is never taken for a whole one).
  Trial MakeTrial(const SpaceSpec& space, uint64_t seed, const RaceLimits* limits) const {
    TrainConfig cfg = job_.base;
    cfg.space = space;
    cfg.seed = seed;
    cfg.sac.dropout = 0.0;
    if (limits) cfg.stop_below = StopBelow(*limits);
    return TrialOf(cfg);
  }

 public:
  // A trial of `cfg` as the search's candidates are (salted id), e.g. a
  // one-run method's selector run.
  static Trial TrialOf(const TrainConfig& cfg) {
    Trial t;
    t.config = cfg;
    t.config_yaml = ToYaml(t.config);
    // Salted: a candidate never shares an id with a grid trial of the same
    // config (ids belong to one experiment of the store). Its checkpoints
    // change no number: the id is that of checkpoint_freq 0, what candidates
    // had before they checkpointed, so stored ones keep their ids.
    TrainConfig id_config = t.config;
    id_config.checkpoint_freq = 0;
    t.id = TrialId(IdentityText(id_config) + "role: search candidate\n");
    return t;
  }
  // Trains `t` (or takes its stored scores) as a candidate is.
  Scores TrainTrial(const Trial& t) { return Run(t, ScoreMetric::kAll); }

 private:

  std::shared_future<std::optional<Scores>> Launch(const Trial& t, int64_t priority) {
    return std::async(std::launch::async, [this, t, priority] { return RunCandidate(t, priority); }).share();
  }

  bool Wanted(const std::string& id) {
    std::lock_guard lock(mu_);
    return wanted_.count(id) > 0;
  }

  // Scores of a candidate: from the store when done or when the store holds
  // the same run under another id (same_runs.h), else trained in a child
  // process. nullopt when it was dropped from the wanted list before starting.
  // Another search of this experiment training the same run (a shared start
  // space, the other mode's twin of a candidate): this one gives its slot
  // back, waits for it and looks again (a failed run is tried again by the
  // next search that needs it; a raced twin that the other's record would
  // have stopped trains itself).
  std::optional<Scores> RunCandidate(const Trial& t, int64_t priority) {
    const std::string run = "run " + TrialId(RunKey(t.config));
    for (;;) {
      if (std::optional<Scores> s = StoredScores(t)) return s;
      if (!Wanted(t.id)) return std::nullopt;
      // Dropped while waiting (its round withdrawn, the search over): out
      // without a slot, so a finished search does not wait for one.
      SlotGuard slot(*ctx_.slots, priority, [&] { return !Wanted(t.id); });
      if (!slot.held() || !Wanted(t.id)) return std::nullopt;
      if (!ctx_.claims.TryAcquire(run)) {
        slot.Release();
        ctx_.claims.WaitFree(run);
        continue;
      }
      const ClaimGuard claim(ctx_.claims, run);
      if (std::optional<Scores> s = StoredScores(t)) return s;
      return Train(t);
    }
  }

  // The stored scores when the trial is done (registering it first; `count`:
  // as a reused candidate).
  std::optional<Scores> StoredScores(const Trial& t, bool count = true) {
    std::lock_guard lock(ctx_.store_mu);
    ctx_.store->AddTrials({TrialSpec{t.id, ctx_.candidates, t.config.task, t.config.space.ToString(), t.config.seed,
                                     t.config.total_steps, t.config_yaml, TrialId(RunKey(t.config))}});
    const auto row = ctx_.store->Trial(t.id);
    if (row && row->status == TrialStatus::kDone) {
      if (count) ++ctx_.reused;
      return ctx_.store->TrialScores(t.id);
    }
    if (const std::optional<std::string> from = TakeSameRun(*ctx_.store, t.id, t.config, ctx_.opt.exp_dir)) {
      if (count) ++ctx_.reused;
      ctx_.Print(fmt::format("[{}]   candidate {}: the same run as trial {} (its record taken)", tag_,
                             t.config.space.ToString(), *from));
      return ctx_.store->TrialScores(t.id);
    }
    return std::nullopt;
  }

  // Trains the candidate in a child process (holding a slot and its claim).
  Scores Train(const Trial& t) {
    {
      std::lock_guard lock(ctx_.store_mu);
      ctx_.store->MarkRunning(t.id);
    }
    std::optional<TrialOutcome> outcome = ctx_.exec->RunCandidate(t);
    const std::string why = outcome->ok ? "" : (outcome->message.empty() ? "failed" : outcome->message);
    std::lock_guard lock(ctx_.store_mu);
    if (!why.empty()) {
      ctx_.store->MarkFailed(t.id, why);
      throw std::runtime_error(fmt::format("candidate '{}' (trial {}) failed: {}", t.config.space.ToString(), t.id, why));
    }
    ctx_.store->CompleteTrial(t.id, outcome->episodes, outcome->evals, outcome->scores, outcome->wall_seconds,
                              outcome->provenance);
    ++ctx_.trained;
    return outcome->scores;
  }

  StageContext& ctx_;
  const SearchJob& job_;
  const SearchVariant& v_;
  std::string tag_;
  std::mutex mu_;
  std::set<std::string> wanted_;
  std::vector<Trial> deferred_;  // the held-back rest of a round whose first candidate was in the store
  std::map<std::string, std::shared_future<std::optional<Scores>>> inflight_;
};

// The start space as the task reads it: a task file's own presets (its RS
// of its sensors) become explicit channels, so the search adds to and
// prunes the channels it really trains; the paper's tasks: Canonical().
SpaceSpec StartOnTask(const SpaceSpec& start, const std::string& task) {
  const auto tm = TaskModel::Load(task);
  if (tm->rules().TaskPresets().empty()) return start.Canonical();
  SpaceSpec own = ParseSpaceSpec(start.ToString(), &tm->rules().TaskPresets());
  own.name = "custom";
  return own;
}

// Environment steps the candidates trained (the start space included; the
// probes not): K each, or where the race stopped them.
int64_t CandidateSteps(const SearchResult& res, int64_t k) {
  int64_t n = 0;
  for (const SearchStep& st : res.steps) n += st.stopped_at > 0 ? st.stopped_at : k;
  return n;
}

// What a search job's decisions depend on, a setting a line (the training
// settings as the trial ids see them): <job folder>/search_job.txt.
std::string JobSettingsText(const SearchVariant& v, const SearchJob& job) {
  std::string groups;
  for (const ChannelGroupSpec& g : VariantGroups(v, job.task, job.seed))
    groups += fmt::format(" {}={}", g.name, fmt::join(g.channels, ","));
  std::string text = fmt::format(
      "task: {}\nseed: {}\nK: {}\nmetric: {}\ngrouping: {}\ngroups:{}\nprune: {}\ndropout: {:.17g}\n"
      "threshold: {:.17g}\nprobe_steps: {}\nprobe_episodes: {}\nrace: {}\ncritic_space: {}\n",
      job.task, job.seed, job.base.total_steps, v.metric, v.grouping, groups, v.prune, v.dropout, v.threshold,
      v.probe_steps, v.probe_episodes, RaceText(v.race), v.critic_space ? v.critic_space->ToString() : "same");
  // The settings declared after this block's text was frozen (the method
  // and its settings, 2026-12-22, and everything since: search_settings.h),
  // written so that the folders of the paper's search keep their text.
  text += SearchJobRecordLines(v);
  TrainConfig training_config = job.base;
  training_config.checkpoint_freq = 0;  // changes no number (and was 0 when folders began recording it)
  std::istringstream training(IdentityText(training_config));
  for (std::string line; std::getline(training, line);) text += "training: " + line + "\n";
  return text;
}

std::string FirstDifference(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  for (std::string la, lb;;) {
    const bool ha = static_cast<bool>(std::getline(ia, la)), hb = static_cast<bool>(std::getline(ib, lb));
    if (!ha && !hb) return "";
    if (!ha) la = "(nothing)";
    if (!hb) lb = "(nothing)";
    if (la != lb) return fmt::format("'{}' -> '{}'", la, lb);
  }
}

}  // namespace

void CheckSearchJobFolder(const Experiment& exp, const SearchJob& job, const std::string& exp_dir) {
  const SearchVariant& v = exp.searches.at(job.variant);
  const std::string dir = exp_dir + "/" + job.dir;
  const std::string text = JobSettingsText(v, job);
  const std::string path = dir + "/search_job.txt";
  if (fs::exists(path)) {
    const std::string old = ReadTextFile(path);
    if (old != text) {
      throw std::invalid_argument(fmt::format("'{}' holds a search of other settings ({}): use another folder", dir,
                                              FirstDifference(old, text)));
    }
    return;
  }
  // Folders from before search_job.txt: what result.yaml records must match.
  const std::string result = dir + "/result.yaml";
  if (!fs::exists(result)) return;
  try {
    const YAML::Node n = YAML::LoadFile(result);
    const auto differs = [&](const char* key, const std::string& want) {
      if (n[key] && n[key].as<std::string>() != want) {
        throw std::invalid_argument(fmt::format("'{}' holds a search with {} {}, this one has {} {}: use another folder",
                                                dir, key, n[key].as<std::string>(), key, want));
      }
    };
    differs("K", std::to_string(job.base.total_steps));
    differs("metric", v.metric);
    differs("grouping", v.grouping);
    differs("task", job.task);
  } catch (const YAML::Exception&) {
    // An unreadable result is reported where it is read.
  }
}

namespace {

// A one-run method's job (search/one_run.h): the selector run is trained as
// a candidate is (a trial of the store, in a child process; reused when the
// store has it), read back from its checkpoint, and the groups scored on it.
// `extra` gets result.yaml's lines: the method, the selector trial and the
// env steps spent (training, and the masked method's evaluations).
SearchResult RunOneRun(StageContext& ctx, StudyTrainer& trainer, const SearchJob& job, const SearchVariant& v,
                       SelectMethod method, SearchOptions so, SearchJournal& journal, const std::string& dir,
                       const std::string& tag, std::string& extra) {
  // A group whose channels are all in the start space adds nothing (Algorithm
  // 1 never proposes it either): left out before the selector run trains.
  std::erase_if(so.groups, [&](const ChannelGroupSpec& g) {
    return std::all_of(g.channels.begin(), g.channels.end(), [&](const std::string& c) { return so.start.Has(c); });
  });
  if (so.groups.empty()) {
    throw std::invalid_argument(fmt::format("{}: every candidate group is inside the start space {}: nothing to select",
                                            tag, so.start.ToString()));
  }
  const TrainConfig cfg =
      SelectorConfig(job.base, method, so.start, so.groups, method == SelectMethod::kGates ? v.gate_penalty : v.mask_rate);
  const Trial t = StudyTrainer::TrialOf(cfg);
  ctx.Print(fmt::format("[{}] {} selector run: {} for {} steps{}", tag, v.method, cfg.space.ToString(), cfg.total_steps,
                        cfg.mask.Active()    ? fmt::format(" (mask groups {}, rate {})", GroupMaskText(cfg.mask), cfg.mask.rate)
                        : cfg.lasso.Active() ? fmt::format(" (lasso groups {}, penalty {})", InputGroupsText(cfg.lasso.groups),
                                                           cfg.lasso.penalty)
                                             : ""));
  trainer.TrainTrial(t);
  const std::string ckpt = TrialDir(ctx.opt.exp_dir, t.id) + "/checkpoint.ckpt";
  if (!fs::exists(ckpt)) {
    throw std::runtime_error(fmt::format("the {} selector run (trial {}) is in the store but its checkpoint {} is gone: "
                                         "remove the trial from the store to train it again",
                                         v.method, t.id, ckpt));
  }
  SacLearner selector(cfg);
  selector.LoadCheckpoint(ckpt);
  extra = fmt::format("method: {}\nselector_trial: {}\nselector_steps: {}\n", v.method, t.id, selector.steps_done());
  so.prune = false;
  so.race.clear();
  // What scoring the groups on the selector costs beside its training (the
  // store has that): env steps and seconds, recorded in result.yaml.
  const auto start_time = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  };
  if (method == SelectMethod::kMasked) {
    // Every step is scored again from the selector (deterministic episodes of
    // one policy: the same scores), not taken from an interrupted journal, so
    // evaluation_steps and evaluation_seconds count the whole search.
    if (!journal.replay.empty()) {
      ctx.Print(fmt::format("[{}] scoring the {} journal steps again on the selector run", tag, journal.replay.size()));
      journal.replay.clear();
      WriteFileAtomic(dir + "/search.journal", "");
    }
    MaskedScorer scorer(selector, v.probe_episodes, ProbeOptions{}.eval_seed, v.mask_margin);
    SearchResult res = RunSearch(scorer, so, &journal);
    extra += MethodSettingLines(v) + fmt::format("evaluation_steps: {}\nevaluation_seconds: {:.3f}\n",
                                                 scorer.evaluation_steps(), seconds());
    return res;
  }
  const bool gates = method == SelectMethod::kGates;
  const GroupScores sal = gates ? MeasureGates(selector, so.start, so.groups, v.gate_threshold)
                                : MeasureSaliency(selector, so.start, so.groups, v.saliency_states, job.seed,
                                                  v.saliency_threshold, v.saliency_reference == "strongest");
  const double measure_seconds = seconds();
  SearchResult res = ThresholdSelection(sal, so.start, so.groups);
  std::string csv = "group,dims,actor,critic,relative_actor,relative_critic,selected\n";
  const auto relative = [](double x, double ref) { return ref > 0.0 ? x / ref : 0.0; };
  csv += fmt::format("(start),,{:.17g},{:.17g},{:.17g},{:.17g},1\n", sal.start_actor, sal.start_critic,
                     relative(sal.start_actor, sal.reference_actor), relative(sal.start_critic, sal.reference_critic));
  for (const GroupScore& g : sal.groups) {
    csv += fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{}\n", g.group, g.dims, g.actor, g.critic, g.relative_actor,
                       g.relative_critic, g.selected ? 1 : 0);
  }
  WriteFileAtomic(dir + (gates ? "/gates.csv" : "/saliency.csv"), csv);
  // The journal is the record the report reads (the steps are computed at
  // once, so none is replayed).
  std::string text;
  for (const SearchStep& st : res.steps) {
    text += JournalLine(st);
    if (journal.on_step) journal.on_step(st);
  }
  WriteFileAtomic(dir + "/search.journal", text);
  // saliency_samples: the buffer states the gradients were averaged over
  // (saliency_states, or the whole buffer when it holds fewer).
  extra += MethodSettingLines(v) + (gates ? "" : fmt::format("saliency_samples: {}\n", sal.samples)) +
           fmt::format("evaluation_steps: 0\nevaluation_seconds: {:.3f}\n", measure_seconds);
  return res;
}

// One search job, start to end (or from its journal).
SearchJobResult RunJob(StageContext& ctx, const SearchJob& job, bool& was_done) {
  const SearchVariant& v = ctx.exp->searches.at(job.variant);
  const std::string dir = ctx.opt.exp_dir + "/" + job.dir;
  CheckSearchJobFolder(*ctx.exp, job, ctx.opt.exp_dir);
  MakeDirInside(ctx.opt.exp_dir, dir);
  if (!fs::exists(dir + "/search_job.txt")) WriteFileAtomic(dir + "/search_job.txt", JobSettingsText(v, job));
  SearchJobResult done = ReadSearchJobResult(dir);
  if (done.ok && done.race != RaceText(v.race)) {
    throw std::invalid_argument(fmt::format("'{}' holds a search with race {}, this one races {}: use another folder",
                                            dir, done.race, RaceText(v.race)));
  }
  was_done = done.ok;
  if (done.ok) return done;
  const std::string tag = fmt::format("{} {} s{}", v.name, job.task, job.seed);
  SearchOptions so;
  so.start = StartOnTask(v.start, job.task);
  so.groups = VariantGroups(v, job.task, job.seed);
  so.metric = ParseScoreMetric(v.metric);
  so.prune = v.prune;
  so.seed = job.seed;
  so.race = v.race;
  so.steps = job.base.total_steps;
  const std::string jpath = dir + "/search.journal";
  SearchJournal journal;
  journal.replay = ReadJournal(jpath);
  if (!journal.replay.empty()) ctx.Print(fmt::format("[{}] resuming with {} finished steps", tag, journal.replay.size()));
  // Rewrite the journal without a line a kill may have cut short.
  {
    std::string text;
    for (const SearchStep& st : journal.replay) text += JournalLine(st);
    WriteFileAtomic(jpath, text);
  }
  journal.on_step = [&](const SearchStep& st) {
    AppendToFile(jpath, JournalLine(st));
    ctx.Print(fmt::format("[{}] step {}: +{} -> {:.2f} {}{}", tag, st.index, st.group.empty() ? "(start)" : st.group,
                          st.score, st.accepted ? "ACCEPTED" : "rejected",
                          st.pruned.empty() ? "" : fmt::format(", pruned {}", fmt::join(st.pruned, ","))));
  };
  SearchResult res;
  std::string extra;  // result.yaml's lines of a one-run method
  {
    StudyTrainer trainer(ctx, job, v, tag);
    const SelectMethod method = ParseSelectMethod(v.method);
    if (method == SelectMethod::kPaper) {
      res = RunSearch(trainer, so, &journal);
    } else {
      res = RunOneRun(ctx, trainer, job, v, method, so, journal, dir, tag, extra);
    }
  }
  // The fast mode adds the race's columns: where a candidate stopped (0 =
  // trained K), its running All there and the limit it fell below.
  const bool racing = !v.race.empty();
  std::string csv = std::string("index,group,space,score,accepted,pruned,best_after") +
                    (racing ? ",stopped_at,race_score,race_limit" : "") + "\n";
  for (const SearchStep& st : res.steps) {
    csv += fmt::format("{},{},\"{}\",{:.17g},{},{},\"{}\"", st.index, st.group, st.space, st.score,
                       st.accepted ? 1 : 0, fmt::join(st.pruned, " "), st.best_after);
    if (racing) csv += fmt::format(",{},{:.17g},{:.17g}", st.stopped_at, st.race_score, st.race_limit);
    csv += "\n";
  }
  WriteFileAtomic(dir + "/search.csv", csv);
  WriteFileAtomic(dir + "/result.yaml",
                  fmt::format("search: {}\ntask: {}\nseed: {}\nmetric: {}\ngrouping: {}\nK: {}\nselected_groups: [{}]\n"
                              "selected_space: \"{}\"\nscore: {:.17g}\n{}{}",
                              v.name, job.task, job.seed, v.metric, v.grouping, job.base.total_steps,
                              fmt::join(res.selected_groups, ", "), res.best.ToString(), res.best_score,
                              racing ? fmt::format("race: \"{}\"\ncandidate_steps: {}\n", RaceText(v.race),
                                                   CandidateSteps(res, job.base.total_steps))
                                     : "",
                              extra));
  ctx.Print(fmt::format("[{}] selected {} (score {:.2f}; groups added: {})", tag, res.best.ToString(), res.best_score,
                        res.selected_groups.empty() ? "none" : fmt::format("{}", fmt::join(res.selected_groups, ", "))));
  return ReadSearchJobResult(dir);
}

}  // namespace

std::string SearchCandidatesName(const Experiment& exp) { return exp.name + ".search"; }

namespace {

bool Hardware(const std::string& channel) {
  const ChannelDef* def = FindChannel(channel);
  return def == nullptr || def->hardware;  // an unknown name is refused elsewhere
}

// The groups as the variant has them; with hardware_only, without the
// channels hardware does not measure (a group left empty goes), after
// checking that the start space is measurable.
std::vector<ChannelGroupSpec> HardwareGroups(const SearchVariant& v, const std::string& task,
                                             std::vector<ChannelGroupSpec> groups) {
  if (!v.hardware_only) return groups;
  std::vector<std::string> bad;
  for (const ChannelRequest& c : StartOnTask(v.start, task).channels)
    if (!Hardware(c.name)) bad.push_back(c.name);
  if (!bad.empty()) {
    throw std::invalid_argument(fmt::format("hardware_only: the start space {} has channels real hardware does not "
                                            "measure directly: {} (start from rs or a space of hardware channels)",
                                            v.start.ToString(), fmt::join(bad, ", ")));
  }
  std::vector<ChannelGroupSpec> out;
  for (ChannelGroupSpec& g : groups) {
    std::erase_if(g.channels, [](const std::string& c) { return !Hardware(c); });
    if (!g.channels.empty()) out.push_back(std::move(g));
  }
  return out;
}

}  // namespace

std::vector<ChannelGroupSpec> VariantGroups(const SearchVariant& v, const std::string& task, uint64_t seed) {
  if (v.grouping == "custom") {
    std::vector<ChannelGroupSpec> out;
    for (const auto& [name, chans] : v.groups) out.push_back({name, chans});
    return HardwareGroups(v, task, std::move(out));
  }
  const auto tm = TaskModel::Load(task);
  if (v.grouping == "random") {
    return HardwareGroups(v, task, RandomGroups(tm->model(), &tm->rules(), StartOnTask(v.start, task), seed));
  }
  return HardwareGroups(v, task, SemanticGroups(tm->model(), &tm->rules()));
}

std::vector<SearchStep> ReadSearchSteps(const std::string& job_dir) { return ReadJournal(job_dir + "/search.journal"); }

SearchJobResult ReadSearchJobResult(const std::string& job_dir) {
  SearchJobResult r;
  const std::string path = job_dir + "/result.yaml";
  if (!fs::exists(path)) return r;
  try {
    const YAML::Node n = YAML::LoadFile(path);
    r.selected_space = ParseSpaceSpec(n["selected_space"].as<std::string>());
    r.score = n["score"].as<double>();
    for (const auto& g : n["selected_groups"]) r.selected_groups.push_back(g.as<std::string>());
    if (n["race"]) r.race = n["race"].as<std::string>();
    if (n["candidate_steps"]) r.candidate_steps = n["candidate_steps"].as<int64_t>();
    r.ok = true;
  } catch (const YAML::Exception& e) {
    r.message = "unreadable " + path + ": " + e.what();
  } catch (const std::invalid_argument& e) {
    r.message = path + " names no valid space: " + e.what();
  }
  return r;
}

SearchStageSummary RunSearchStage(const Experiment& exp, const RunOptions& opt, StageExecutor* exec) {
  SearchStageSummary sum;
  sum.jobs = static_cast<int>(exp.search_jobs.size());
  sum.results.resize(exp.search_jobs.size());
  if (exp.search_jobs.empty()) return sum;
  fs::create_directories(opt.exp_dir);
  StageContext ctx;
  ctx.exp = &exp;
  ctx.opt = opt;
  ctx.candidates = SearchCandidatesName(exp);
  ctx.store = ResultStore::Open(StorePath(opt.exp_dir));
  ctx.store->PutExperiment(ctx.candidates, exp.source_yaml);
  ctx.store->RequeueRunning();
  WarnIfOtherBlas(*ctx.store, ctx.candidates);
  UseExecutor(ctx, exec);
  const int pool = ctx.exec->slots();
  // Enough jobs at once to keep the pool busy between acceptances.
  const size_t workers = std::min(exp.search_jobs.size(), static_cast<size_t>(4 * pool));
  std::atomic<size_t> next{0};
  std::mutex sum_mu;
  std::vector<std::thread> threads;
  for (size_t w = 0; w < workers; ++w) {
    threads.emplace_back([&] {
      for (size_t j = next++; j < exp.search_jobs.size(); j = next++) {
        SearchJobResult r;
        bool was_done = false;
        try {
          r = RunJob(ctx, exp.search_jobs[j], was_done);
          if (!r.ok && r.message.empty()) r.message = "no result";
        } catch (const std::exception& e) {
          r.ok = false;
          r.message = e.what();
        }
        std::lock_guard lock(sum_mu);
        sum.results[j] = r;
        if (was_done) {
          ++sum.already_done;
        } else if (r.ok) {
          ++sum.completed;
        } else {
          ++sum.failed;
          const SearchJob& job = exp.search_jobs[j];
          ctx.Print(fmt::format("search {} {} seed {} FAILED: {}", exp.searches[job.variant].name, job.task, job.seed,
                                r.message));
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  sum.candidates_trained = ctx.trained;
  sum.candidates_reused = ctx.reused;
  sum.probes = ctx.probes;
  return sum;
}

std::vector<std::string> GroupsInFinalSpace(const Experiment& exp, const SearchJob& job, const SearchJobResult& r) {
  std::vector<std::string> out;
  if (!r.ok) return out;
  const SpaceSpec& final_space = r.selected_space;
  for (const ChannelGroupSpec& g : VariantGroups(exp.searches.at(job.variant), job.task, job.seed)) {
    if (std::any_of(g.channels.begin(), g.channels.end(), [&](const std::string& c) { return final_space.Has(c); })) {
      out.push_back(g.name);
    }
  }
  return out;
}

std::vector<SelectionCount> CountSelections(const Experiment& exp, const std::string& exp_dir) {
  std::vector<SelectionCount> out;
  for (size_t vi = 0; vi < exp.searches.size(); ++vi) {
    const SearchVariant& v = exp.searches[vi];
    std::vector<std::string> tasks;
    for (const SearchJob& job : exp.search_jobs)
      if (job.variant == vi && std::find(tasks.begin(), tasks.end(), job.task) == tasks.end()) tasks.push_back(job.task);
    for (const std::string& task : tasks) {
      SelectionCount c{v.name, task, 0, {}};
      if (v.grouping != "random") {  // fixed names: semantic or custom
        for (const ChannelGroupSpec& g : VariantGroups(v, task, 0)) c.groups.emplace_back(g.name, 0);
      }
      for (const SearchJob& job : exp.search_jobs) {
        if (job.variant != vi || job.task != task) continue;
        const SearchJobResult r = ReadSearchJobResult(exp_dir + "/" + job.dir);
        if (!r.ok) continue;
        ++c.runs;
        for (const std::string& g : GroupsInFinalSpace(exp, job, r)) {
          auto it = std::find_if(c.groups.begin(), c.groups.end(), [&](const auto& p) { return p.first == g; });
          if (it == c.groups.end()) {
            c.groups.emplace_back(g, 1);
          } else {
            ++it->second;
          }
        }
      }
      out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace obspace
