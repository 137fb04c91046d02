#include "obspace/rl/callbacks.h"

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "obspace/rl/learner.h"
#include "obspace/util/files.h"
#include "obspace/util/tensor_archive.h"

namespace obspace {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

#define LOG_INT(key, member) \
  LogColumn{key, "{}", true, [](const LogRow& r) { return static_cast<double>(r.member); }, \
            [](LogRow& r, double v) { r.member = static_cast<int64_t>(v); }}
#define LOG_DBL(key, fmt, member) \
  LogColumn{key, fmt, false, [](const LogRow& r) { return r.member; }, [](LogRow& r, double v) { r.member = v; }}

}  // namespace

const std::vector<LogColumn>& LogColumns() {
  static const std::vector<LogColumn> kColumns = {
      LOG_INT("time/total_timesteps", step),
      LOG_DBL("time/time_elapsed", "{:.3f}", time_s),
      LOG_DBL("time/fps", "{:.1f}", fps),
      LOG_INT("time/episodes", episodes),
      LOG_DBL("rollout/ep_rew_mean", "{:.6g}", ep_rew_mean),
      LOG_DBL("rollout/ep_len_mean", "{:.6g}", ep_len_mean),
      LOG_INT("train/n_updates", n_updates),
      LOG_DBL("train/critic_loss", "{:.6g}", train.critic_loss),
      LOG_DBL("train/actor_loss", "{:.6g}", train.actor_loss),
      LOG_DBL("train/ent_coef", "{:.6g}", train.alpha),
      LOG_DBL("train/ent_coef_loss", "{:.6g}", train.alpha_loss),
      LOG_DBL("train/q_mean", "{:.6g}", train.q_mean),
      LOG_DBL("train/entropy", "{:.6g}", train.entropy),
  };
  return kColumns;
}

// --- EpisodeLog ---

void EpisodeLog::Save(TensorArchive& ar) const {
  std::vector<int64_t> ints;
  std::vector<double> rets;
  for (const EpisodeRecord& e : episodes_) {
    ints.insert(ints.end(), {e.step, e.length, e.terminated ? 1 : 0});
    rets.push_back(e.ret);
  }
  ar.PutI64("episodes_i", ints);
  ar.PutF64("episodes_r", rets);
}

void EpisodeLog::Load(const TensorArchive& ar) {
  const auto ints = ar.I64("episodes_i");
  const auto rets = ar.F64("episodes_r");
  if (ints.size() != 3 * rets.size()) throw ArchiveError("episodes_i and episodes_r disagree in length");
  episodes_.clear();
  for (size_t k = 0; k < rets.size(); ++k)
    episodes_.push_back({ints[3 * k], rets[k], ints[3 * k + 1], ints[3 * k + 2] != 0});
}

void EpisodeLog::WriteFiles(const std::string& run_dir) const {
  std::string f = "step,return,length,terminated\n";
  for (const EpisodeRecord& e : episodes_)
    f += fmt::format("{},{:.17g},{},{}\n", e.step, e.ret, e.length, e.terminated ? 1 : 0);
  WriteFileAtomic(run_dir + "/episodes.csv", f);
}

// --- TrainCallback, CallbackList ---

void TrainCallback::Stateful(std::vector<TrainCallback*>& out) {
  if (!StateName().empty()) out.push_back(this);
}

CallbackList::CallbackList(const std::vector<TrainCallback*>& callbacks) {
  for (TrainCallback* c : callbacks) Add(c);
}

void CallbackList::Add(TrainCallback* callback) {
  if (!callback) throw std::invalid_argument("CallbackList: a null callback");
  std::vector<TrainCallback*> have, adding;
  Stateful(have);
  callback->Stateful(adding);
  for (const TrainCallback* a : adding) {
    for (const TrainCallback* h : have) {
      if (h->StateName() == a->StateName()) {
        throw std::invalid_argument("CallbackList: two callbacks keep state under the name '" + a->StateName() +
                                    "'; a run's stateful callbacks need names of their own");
      }
    }
  }
  callbacks_.push_back(callback);
}

bool CallbackList::OnStep(int64_t step) {
  bool go_on = true;
  for (TrainCallback* c : callbacks_) go_on = c->OnStep(step) && go_on;  // every member sees the step
  return go_on;
}

void CallbackList::OnEpisode(const EpisodeRecord& e) {
  for (TrainCallback* c : callbacks_) c->OnEpisode(e);
}

void CallbackList::OnEvaluation(const EvalResult& e) {
  for (TrainCallback* c : callbacks_) c->OnEvaluation(e);
}

void CallbackList::OnLog(const LogRow& row) {
  for (TrainCallback* c : callbacks_) c->OnLog(row);
}

void CallbackList::Stateful(std::vector<TrainCallback*>& out) {
  TrainCallback::Stateful(out);  // a list subclass may keep state of its own
  for (TrainCallback* c : callbacks_) c->Stateful(out);
}

// --- ProgressLog ---

ProgressLog::ProgressLog(const EpisodeLog& episodes) : episodes_(episodes), tty_(isatty(STDERR_FILENO) != 0) {}

void ProgressLog::OnBegin(SacLearner& l) {
  wall_start_ = Now();
  last_print_ = 0.0;
  steps_at_start_ = l.steps_done();
}

void ProgressLog::OnStep(SacLearner& l, TrainCallback* cb) {
  const int64_t t = l.steps_done();
  const TrainConfig& cfg = l.config();
  if (t % cfg.log_interval == 0 || t == cfg.total_steps) {
    LogRow row;
    row.step = t;
    row.time_s = Now() - wall_start_;
    row.fps = row.time_s > 0 ? (t - steps_at_start_) / row.time_s : 0.0;
    const auto& eps = episodes_.episodes();
    row.episodes = static_cast<int64_t>(eps.size());
    const size_t n = std::min<size_t>(100, eps.size());
    for (size_t i = eps.size() - n; i < eps.size(); ++i) {
      row.ep_rew_mean += eps[i].ret / n;
      row.ep_len_mean += static_cast<double>(eps[i].length) / n;
    }
    row.n_updates = l.backend().num_updates();
    row.train = l.last_update();
    rows_.push_back(row);
    if (cb) cb->OnLog(row);
    if (!tty_) Print(l, true);
  }
  if (tty_ && (t & 127) == 0) Print(l, false);
}

void ProgressLog::OnEnd(SacLearner& l, TrainCallback*) {
  if (tty_ && console_) {
    Print(l, true);
    std::fputc('\n', stderr);
  }
}

void ProgressLog::Print(const SacLearner& l, bool force) {
  if (!console_ && tty_) return;  // several learners would overwrite one console line
  const double now = Now();
  if (!force && now - last_print_ < 0.5) return;
  last_print_ = now;
  const TrainConfig& cfg = l.config();
  const int64_t t = l.steps_done();
  const double el = now - wall_start_;
  const double sps = el > 0 ? (t - steps_at_start_) / el : 0.0;
  const double eta = sps > 0 ? (cfg.total_steps - t) / sps : 0.0;
  const double recent = rows_.empty() ? 0.0 : rows_.back().ep_rew_mean;
  const std::string line = fmt::format("{} {} seed {}: step {}/{} | {:.0f} steps/s | ETA {:.0f}s | ep_rew_mean {:.1f}",
                                       cfg.task, l.space()->spec().ToString(), cfg.seed, t, cfg.total_steps, sps,
                                       eta, recent);
  if (tty_) {
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
  } else {
    spdlog::info("{}", line);
  }
}

void ProgressLog::Save(TensorArchive& ar) const {
  std::vector<double> flat;
  for (const LogRow& r : rows_)
    for (const LogColumn& c : LogColumns()) flat.push_back(c.get(r));
  ar.PutF64("log_rows", flat);
}

void ProgressLog::Load(const TensorArchive& ar) {
  const auto flat = ar.F64("log_rows");
  const size_t w = LogColumns().size();
  rows_.clear();
  for (size_t k = 0; k + w <= flat.size(); k += w) {
    LogRow r;
    for (size_t j = 0; j < w; ++j) LogColumns()[j].set(r, flat[k + j]);
    rows_.push_back(r);
  }
}

void ProgressLog::WriteFiles(const std::string& run_dir) const {
  std::string f;
  for (const LogColumn& c : LogColumns()) f += (f.empty() ? "" : ",") + std::string(c.key);
  f += "\n";
  for (const LogRow& r : rows_) {
    std::string line;
    for (const LogColumn& c : LogColumns()) {
      if (!line.empty()) line += ',';
      line += c.integer ? fmt::format("{}", static_cast<int64_t>(c.get(r))) : fmt::format(fmt::runtime(c.format), c.get(r));
    }
    f += line + "\n";
  }
  WriteFileAtomic(run_dir + "/progress.csv", f);
}

// --- EvaluationLog ---

void EvaluationLog::OnStep(SacLearner& l, TrainCallback* cb) {
  const TrainConfig& cfg = l.config();
  if (cfg.eval_freq > 0 && l.steps_done() % cfg.eval_freq == 0) {
    evals_.push_back(l.Evaluate(cfg.eval_episodes, cfg.seed + kEvalSeedOffset));
    if (cb) cb->OnEvaluation(evals_.back());
  }
}

void EvaluationLog::Save(TensorArchive& ar) const {
  std::vector<int64_t> ints;
  std::vector<double> rets;
  for (const EvalResult& e : evals_) {
    ints.push_back(e.step);
    ints.push_back(static_cast<int64_t>(e.returns.size()));
    for (size_t k = 0; k < e.returns.size(); ++k) {
      ints.push_back(e.lengths[k]);
      rets.push_back(e.returns[k]);
    }
  }
  ar.PutI64("evals_i", ints);
  ar.PutF64("evals_r", rets);
}

void EvaluationLog::Load(const TensorArchive& ar) {
  const auto ints = ar.I64("evals_i");
  const auto rets = ar.F64("evals_r");
  evals_.clear();
  size_t pi = 0, pr = 0;
  while (pi < ints.size()) {
    EvalResult e;
    e.step = ints.at(pi++);
    const int64_t n = ints.at(pi++);
    for (int64_t k = 0; k < n; ++k) {
      e.lengths.push_back(ints.at(pi++));
      e.returns.push_back(rets.at(pr++));
    }
    Summarize(e);
    evals_.push_back(std::move(e));
  }
}

void EvaluationLog::WriteFiles(const std::string& run_dir) const {
  std::string f = "step,mean_reward,std_reward,mean_ep_length,returns\n";
  for (const EvalResult& e : evals_) {
    std::string rets;
    for (double r : e.returns) rets += (rets.empty() ? "" : " ") + fmt::format("{:.6g}", r);
    f += fmt::format("{},{:.6g},{:.6g},{:.1f},{}\n", e.step, e.mean, e.std, e.mean_length, rets);
  }
  WriteFileAtomic(run_dir + "/evaluations.csv", f);
}

// --- CheckpointSaver ---

void CheckpointSaver::AfterStep(SacLearner& l, TrainCallback* cb) {
  const TrainConfig& cfg = l.config();
  if (!l.run_dir().empty() && cfg.checkpoint_freq > 0 && l.steps_done() % cfg.checkpoint_freq == 0) {
    l.SaveCheckpoint(l.run_dir() + "/checkpoint.ckpt", cb);
    l.WriteFiles();
  }
}

void CheckpointSaver::OnEnd(SacLearner& l, TrainCallback* cb) {
  if (!l.run_dir().empty()) {
    l.SaveCheckpoint(l.run_dir() + "/checkpoint.ckpt", cb);
    l.WriteFiles();
  }
}

}  // namespace obspace
