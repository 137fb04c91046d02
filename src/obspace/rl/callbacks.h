// The learn loop's parts, in the way Stable-Baselines3 splits `learn` from
// its callbacks: SacLearner (rl/learner.h) runs env steps and SAC updates;
// everything else a run does after a step is a LearnerPart in a list, each
// with its own records, its own checkpoint entries and its own file:
//   EpisodeLog       every finished episode          episodes.csv
//   ProgressLog      a row every log_interval steps  progress.csv, the console line
//   EvaluationLog    an evaluation every eval_freq   evaluations.csv
//   CheckpointSaver  the checkpoint every checkpoint_freq steps and at the end
// TrainCallback is the user's hook (SB3's BaseCallback): it observes the same
// events, may stop training and may keep state across a resume;
// CallbackList makes several one (SB3's CallbackList).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "obspace/rl/backend.h"
#include "obspace/rl/evaluation.h"

namespace obspace {

class SacLearner;
class TensorArchive;

// A progress.csv row (SB3 logger keys).
struct LogRow {
  int64_t step = 0;
  double time_s = 0.0, fps = 0.0;
  int64_t episodes = 0;
  double ep_rew_mean = 0.0, ep_len_mean = 0.0;  // last 100 episodes (SB3)
  int64_t n_updates = 0;
  UpdateStats train;                             // the latest update
};

// The one list of LogRow's fields: progress.csv's columns in order, their
// format, and the checkpoint's `log_rows` entry (the same order, as f64).
struct LogColumn {
  const char* key;     // SB3 logger key, e.g. "rollout/ep_rew_mean"
  const char* format;  // fmt spec of the CSV value ("{}" for counts)
  bool integer;
  double (*get)(const LogRow&);
  void (*set)(LogRow&, double);
};
const std::vector<LogColumn>& LogColumns();

// Hooks into training (SB3's BaseCallback). OnStep returning false stops
// training (like SB3's callbacks); the others observe.
//
// A callback with state a resumed run must continue from (a count, a best
// score, a patience) names it: StateName() non-empty and unique among the
// run's callbacks. The learner then saves SaveState's archive inside the
// run's checkpoint (entry `callback:<name>`) at every checkpoint, and hands
// it back to LoadState when training begins after a resume. A stateless
// callback (the default) saves nothing. A checkpoint's state of a callback
// that the resumed run is not given is kept and saved again, never dropped.
class TrainCallback {
 public:
  virtual ~TrainCallback() = default;
  virtual bool OnStep(int64_t /*step*/) { return true; }
  virtual void OnEpisode(const EpisodeRecord&) {}
  virtual void OnEvaluation(const EvalResult&) {}
  virtual void OnLog(const LogRow&) {}
  virtual std::string StateName() const { return ""; }
  virtual void SaveState(TensorArchive&) const {}
  virtual void LoadState(const TensorArchive&) {}
  // Every callback with state here (itself, or a list's members), in order.
  virtual void Stateful(std::vector<TrainCallback*>& out);
};

// Several callbacks as one (SB3's CallbackList): each event goes to every
// member in order; OnStep calls every member and stops training when any
// of them says stop. Members are not owned. Adding a second callback with
// the state name of one already in the list (nested lists included) throws
// std::invalid_argument naming it.
class CallbackList : public TrainCallback {
 public:
  CallbackList() = default;
  explicit CallbackList(const std::vector<TrainCallback*>& callbacks);
  void Add(TrainCallback* callback);
  bool OnStep(int64_t step) override;
  void OnEpisode(const EpisodeRecord& e) override;
  void OnEvaluation(const EvalResult& e) override;
  void OnLog(const LogRow& row) override;
  void Stateful(std::vector<TrainCallback*>& out) override;
  size_t size() const { return callbacks_.size(); }

 private:
  std::vector<TrainCallback*> callbacks_;
};

// A part of the learn loop. The learner calls the parts in list order;
// OnStep comes after env step t and its updates. A part's Save and Load
// write and read its own checkpoint entries; WriteFiles rewrites its file
// in the run folder from its records.
class LearnerPart {
 public:
  virtual ~LearnerPart() = default;
  virtual void OnBegin(SacLearner&) {}
  virtual void OnEpisode(SacLearner&, const EpisodeRecord&) {}
  virtual void OnStep(SacLearner&, TrainCallback* /*cb*/) {}
  // After the user's callback has seen the step too (a checkpoint then holds
  // the callback's state of this step).
  virtual void AfterStep(SacLearner&, TrainCallback* /*cb*/) {}
  virtual void OnEnd(SacLearner&, TrainCallback* /*cb*/) {}
  virtual void Save(TensorArchive&) const {}
  virtual void Load(const TensorArchive&) {}
  virtual void WriteFiles(const std::string& /*run_dir*/) const {}
};

class EpisodeLog : public LearnerPart {
 public:
  void OnEpisode(SacLearner&, const EpisodeRecord& e) override { episodes_.push_back(e); }
  void Save(TensorArchive& ar) const override;  // episodes_i {step, length, terminated}, episodes_r
  void Load(const TensorArchive& ar) override;
  void WriteFiles(const std::string& run_dir) const override;  // episodes.csv
  const std::vector<EpisodeRecord>& episodes() const { return episodes_; }

 private:
  std::vector<EpisodeRecord> episodes_;
};

class ProgressLog : public LearnerPart {
 public:
  explicit ProgressLog(const EpisodeLog& episodes);
  void OnBegin(SacLearner& l) override;
  void OnStep(SacLearner& l, TrainCallback* cb) override;
  void OnEnd(SacLearner& l, TrainCallback* cb) override;
  void Save(TensorArchive& ar) const override;  // log_rows
  void Load(const TensorArchive& ar) override;
  void WriteFiles(const std::string& run_dir) const override;  // progress.csv
  // The live console line on a terminal (lockstep groups turn it off); log
  // lines to a file or pipe are written either way.
  void set_console(bool on) { console_ = on; }
  const std::vector<LogRow>& rows() const { return rows_; }

 private:
  void Print(const SacLearner& l, bool force);

  const EpisodeLog& episodes_;
  std::vector<LogRow> rows_;
  double wall_start_ = 0.0, last_print_ = 0.0;
  int64_t steps_at_start_ = 0;
  bool tty_ = false;
  bool console_ = true;
};

class EvaluationLog : public LearnerPart {
 public:
  void OnStep(SacLearner& l, TrainCallback* cb) override;
  void Save(TensorArchive& ar) const override;  // evals_i {step, n, lengths...}, evals_r
  void Load(const TensorArchive& ar) override;
  void WriteFiles(const std::string& run_dir) const override;  // evaluations.csv
  const std::vector<EvalResult>& evaluations() const { return evals_; }

 private:
  std::vector<EvalResult> evals_;
};

class CheckpointSaver : public LearnerPart {
 public:
  void AfterStep(SacLearner& l, TrainCallback* cb) override;
  void OnEnd(SacLearner& l, TrainCallback* cb) override;
};

}  // namespace obspace
