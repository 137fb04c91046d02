#include "obspace/rl/learner.h"

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "obspace/rl/runtime.h"
#include "obspace/rl/sac_archive.h"
#include "obspace/util/provenance.h"
#include "obspace/util/tensor_archive.h"
#include "obspace/util/files.h"

namespace obspace {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<int64_t> RngWords(const Rng::State& s) { return std::vector<int64_t>(s.begin(), s.end()); }
Rng::State ToRng(const std::vector<int64_t>& v) {
  Rng::State s{};
  for (size_t i = 0; i < 4; ++i) s[i] = static_cast<uint64_t>(v.at(i));
  return s;
}

void MeanStd(const std::vector<double>& x, double& mean, double& std) {
  mean = x.empty() ? 0.0 : std::accumulate(x.begin(), x.end(), 0.0) / x.size();
  double sq = 0.0;
  for (double v : x) sq += (v - mean) * (v - mean);
  std = x.empty() ? 0.0 : std::sqrt(sq / x.size());
}

constexpr uint64_t kEvalSeedOffset = 1'000'000;
constexpr uint64_t kTestSeedOffset = 2'000'000;

}  // namespace

EvalResult EvaluatePolicy(const Policy& policy, Env& env, int episodes, uint64_t seed,
                          const ObsOverride& override_obs) {
  EvalResult r;
  std::vector<float> obs(env.obs_dim()), action(env.action_dim());
  for (int ep = 0; ep < episodes; ++ep) {
    auto o = env.Reset(seed + ep);
    Rng override_rng(seed + ep + 0x0BADC0DEULL);
    double ret = 0.0;
    int64_t len = 0;
    for (;;) {
      std::copy(o.begin(), o.end(), obs.begin());
      if (override_obs) override_obs(obs, override_rng);
      policy(obs, action);
      const StepResult s = env.Step(action);
      ret += s.reward;
      ++len;
      if (s.terminated || s.truncated) break;
      o = s.observation;
    }
    r.returns.push_back(ret);
    r.lengths.push_back(len);
  }
  MeanStd(r.returns, r.mean, r.std);
  r.mean_length = episodes ? std::accumulate(r.lengths.begin(), r.lengths.end(), 0.0) / episodes : 0.0;
  return r;
}

SacLearner::SacLearner(const TrainConfig& cfg, std::string run_dir, std::shared_ptr<const TaskModel> task)
    : cfg_(cfg), run_dir_(std::move(run_dir)) {
  if (task) cfg_.task = task->spec().name;
  Validate(cfg_, /*check_task=*/task == nullptr);
  ConfigureRuntime(cfg_.threads);
  task_ = task ? std::move(task) : TaskModel::Load(cfg_.task);
  SpaceSpec spec = ParseSpaceSpec(cfg_.space);
  if (cfg_.history > 0) spec.history = cfg_.history;
  space_ = ObservationSpace::Build(*task_, spec);
  env_ = std::make_unique<Env>(task_, space_);
  eval_env_ = std::make_unique<Env>(task_, space_);
  const int od = space_->dim(), ad = task_->action_dim();
  backend_ = MakeSacBackend(cfg_.sac, od, ad, cfg_.seed);
  buffer_ = std::make_unique<ReplayBuffer>(std::min(cfg_.sac.buffer_size, cfg_.total_steps), od, ad);
  batch_.Resize(cfg_.sac.batch_size, od, ad);
  action_rng_.Seed(cfg_.seed ^ 0xAC7105ULL);
  sample_rng_.Seed(cfg_.seed ^ 0x5A3B1EULL);
  obs_.resize(od);
  next_obs_.resize(od);
  squashed_.resize(ad);
  env_action_.resize(ad);
  auto o = env_->Reset(cfg_.seed);
  std::copy(o.begin(), o.end(), obs_.begin());
  tty_ = isatty(STDERR_FILENO) != 0;
  if (!run_dir_.empty()) {
    std::filesystem::create_directories(run_dir_);
    WriteFileAtomic(run_dir_ + "/config.yaml", ToYaml(cfg_));
  }
}

SacLearner::~SacLearner() = default;

void SacLearner::ToEnvAction(std::span<const float> a, std::span<float> out) const {
  const mjModel& m = task_->model();
  for (int i = 0; i < m.nu; ++i) {
    const double lo = m.actuator_ctrlrange[2 * i], hi = m.actuator_ctrlrange[2 * i + 1];
    out[i] = static_cast<float>(lo + 0.5 * (a[i] + 1.0) * (hi - lo));
  }
}

Policy SacLearner::DeterministicPolicy() {
  return [this](std::span<const float> obs, std::span<float> action) {
    std::vector<float>& sq = squashed_;
    backend_->Act(obs, /*deterministic=*/true, action_rng_, sq);
    ToEnvAction(sq, action);
  };
}

EvalResult SacLearner::RunEvaluation(int episodes, uint64_t seed) {
  // Its own scratch so that evaluation never touches the training loop state.
  std::vector<float> sq(task_->action_dim());
  Rng unused(0);
  Policy p = [&](std::span<const float> obs, std::span<float> action) {
    backend_->Act(obs, true, unused, sq);
    ToEnvAction(sq, action);
  };
  EvalResult r = EvaluatePolicy(p, *eval_env_, episodes, seed);
  r.step = t_;
  return r;
}

int64_t SacLearner::Learn(TrainCallback* cb) {
  BeginLearn();
  while (Step(cb)) {
  }
  EndLearn();
  return t_;
}

void SacLearner::BeginLearn() {
  wall_start_ = Now();
  last_print_ = 0.0;
  steps_at_start_ = t_;
}

bool SacLearner::Step(TrainCallback* cb) {
  const SacConfig& sc = cfg_.sac;
  if (t_ >= cfg_.total_steps) return false;
  // Uniform random actions until learning_starts (SB3), then the policy.
  if (t_ < sc.learning_starts) {
    for (float& a : squashed_) a = static_cast<float>(action_rng_.Uniform(-1.0, 1.0));
  } else {
    backend_->Act(obs_, /*deterministic=*/false, action_rng_, squashed_);
  }
  ToEnvAction(squashed_, env_action_);
  const StepResult r = env_->Step(env_action_);
  ++t_;
  ep_return_ += r.reward;
  ++ep_length_;
  std::copy(r.observation.begin(), r.observation.end(), next_obs_.begin());
  // A time-limit truncation is stored as not terminated, so it bootstraps;
  // an unstable step is dropped (its next state is MuJoCo's reset, not data).
  if (!r.info.unstable) buffer_->Add(obs_, squashed_, r.reward, next_obs_, r.terminated);
  if (r.terminated || r.truncated) {
    EpisodeRecord rec{t_, ep_return_, ep_length_, r.terminated};
    episodes_.push_back(rec);
    if (cb) cb->OnEpisode(rec);
    ep_return_ = 0.0;
    ep_length_ = 0;
    auto o = env_->Reset();
    std::copy(o.begin(), o.end(), obs_.begin());
  } else {
    obs_.swap(next_obs_);
  }
  if (t_ > sc.learning_starts && t_ % sc.train_freq == 0) {
    for (int g = 0; g < sc.gradient_steps; ++g) {
      buffer_->Sample(sample_rng_, batch_);
      last_update_ = backend_->Update(batch_);
    }
  }
  if (t_ % cfg_.log_interval == 0 || t_ == cfg_.total_steps) {
    LogRow row;
    row.step = t_;
    row.time_s = Now() - wall_start_;
    row.fps = row.time_s > 0 ? (t_ - steps_at_start_) / row.time_s : 0.0;
    row.episodes = static_cast<int64_t>(episodes_.size());
    const size_t n = std::min<size_t>(100, episodes_.size());
    for (size_t i = episodes_.size() - n; i < episodes_.size(); ++i) {
      row.ep_rew_mean += episodes_[i].ret / n;
      row.ep_len_mean += static_cast<double>(episodes_[i].length) / n;
    }
    row.n_updates = backend_->num_updates();
    row.train = last_update_;
    log_rows_.push_back(row);
    if (cb) cb->OnLog(row);
    if (!tty_) PrintProgress(true);
  }
  if (cfg_.eval_freq > 0 && t_ % cfg_.eval_freq == 0) {
    evals_.push_back(RunEvaluation(cfg_.eval_episodes, cfg_.seed + kEvalSeedOffset));
    if (cb) cb->OnEvaluation(evals_.back());
  }
  if (!run_dir_.empty() && cfg_.checkpoint_freq > 0 && t_ % cfg_.checkpoint_freq == 0) {
    SaveCheckpoint(run_dir_ + "/checkpoint.ckpt");
    WriteFiles();
  }
  if (tty_ && (t_ & 127) == 0) PrintProgress(false);
  if (cb && !cb->OnStep(t_)) return false;
  return t_ < cfg_.total_steps;
}

void SacLearner::EndLearn() {
  if (tty_ && progress_) {
    PrintProgress(true);
    std::fputc('\n', stderr);
  }
  if (!run_dir_.empty()) {
    SaveCheckpoint(run_dir_ + "/checkpoint.ckpt");
    WriteFiles();
  }
}

void SacLearner::PrintProgress(bool force) {
  if (!progress_ && tty_) return;  // several learners would overwrite one console line
  const double now = Now();
  if (!force && now - last_print_ < 0.5) return;
  last_print_ = now;
  const double el = now - wall_start_;
  const double sps = el > 0 ? (t_ - steps_at_start_) / el : 0.0;
  const double eta = sps > 0 ? (cfg_.total_steps - t_) / sps : 0.0;
  const double recent = log_rows_.empty() ? 0.0 : log_rows_.back().ep_rew_mean;
  const std::string line = fmt::format("{} {} seed {}: step {}/{} | {:.0f} steps/s | ETA {:.0f}s | ep_rew_mean {:.1f}",
                                       cfg_.task, space_->spec().ToString(), cfg_.seed, t_, cfg_.total_steps, sps,
                                       eta, recent);
  if (tty_) {
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
  } else {
    spdlog::info("{}", line);
  }
}

Scores SacLearner::ComputeScores() {
  Scores s;
  s.episodes = static_cast<int64_t>(episodes_.size());
  std::vector<double> all, half;
  for (const EpisodeRecord& e : episodes_) {
    all.push_back(e.ret);
    if (2 * e.step > cfg_.total_steps) half.push_back(e.ret);
  }
  double sd = 0.0;
  MeanStd(all, s.all, sd);
  MeanStd(half, s.half, sd);
  if (cfg_.test_episodes > 0) s.test = RunEvaluation(cfg_.test_episodes, cfg_.seed + kTestSeedOffset).mean;
  return s;
}

void SacLearner::WriteFiles() const {
  if (run_dir_.empty()) return;
  std::string f =
      "time/total_timesteps,time/time_elapsed,time/fps,time/episodes,rollout/ep_rew_mean,rollout/ep_len_mean,"
      "train/n_updates,train/critic_loss,train/actor_loss,train/ent_coef,train/ent_coef_loss,train/q_mean,"
      "train/entropy\n";
  for (const LogRow& r : log_rows_) {
    f += fmt::format("{},{:.3f},{:.1f},{},{:.6g},{:.6g},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", r.step,
                     r.time_s, r.fps, r.episodes, r.ep_rew_mean, r.ep_len_mean, r.n_updates, r.train.critic_loss,
                     r.train.actor_loss, r.train.alpha, r.train.alpha_loss, r.train.q_mean, r.train.entropy);
  }
  WriteFileAtomic(run_dir_ + "/progress.csv", f);
  f = "step,return,length,terminated\n";
  for (const EpisodeRecord& e : episodes_)
    f += fmt::format("{},{:.17g},{},{}\n", e.step, e.ret, e.length, e.terminated ? 1 : 0);
  WriteFileAtomic(run_dir_ + "/episodes.csv", f);
  f = "step,mean_reward,std_reward,mean_ep_length,returns\n";
  for (const EvalResult& e : evals_) {
    std::string rets;
    for (double r : e.returns) rets += (rets.empty() ? "" : " ") + fmt::format("{:.6g}", r);
    f += fmt::format("{},{:.6g},{:.6g},{:.1f},{}\n", e.step, e.mean, e.std, e.mean_length, rets);
  }
  WriteFileAtomic(run_dir_ + "/evaluations.csv", f);
}

void SacLearner::SaveCheckpoint(const std::string& path) const {
  TensorArchive ar("checkpoint");
  PutBackend(ar, *backend_);
  ar.PutText("config", ToYaml(cfg_));
  ar.PutText("provenance", ProvenanceYaml(CurrentProvenance()));
  // Replay buffer (only the filled rows).
  const int64_t n = buffer_->size();
  auto& rb = const_cast<ReplayBuffer&>(*buffer_);
  ar.PutF32("rb_obs", std::span<const float>(rb.obs().data(), n * rb.obs_dim()));
  ar.PutF32("rb_next_obs", std::span<const float>(rb.next_obs().data(), n * rb.obs_dim()));
  ar.PutF32("rb_actions", std::span<const float>(rb.actions().data(), n * rb.act_dim()));
  ar.PutF32("rb_rewards", std::span<const float>(rb.rewards().data(), n));
  ar.PutF32("rb_terminated", std::span<const float>(rb.terminated().data(), n));
  ar.PutI64("rb_cursor", std::vector<int64_t>{rb.pos(), rb.full() ? 1 : 0});
  // Env state and loop state.
  const EnvState es = env_->SaveState();
  ar.PutF64("env_qpos", es.qpos);
  ar.PutF64("env_qvel", es.qvel);
  ar.PutF64("env_act", es.act);
  ar.PutF64("env_warmstart", es.qacc_warmstart);
  ar.PutF64("env_time", std::vector<double>{es.time});
  ar.PutI64("env_rng", RngWords(es.rng));
  ar.PutI64("env_counters", std::vector<int64_t>{es.elapsed_steps, es.needs_reset ? 1 : 0, es.frame});
  ar.PutF32("env_obs", es.observation);
  ar.PutF32("env_prev_action", es.prev_action);
  ar.PutF32("env_contact_count", es.contact_count);
  ar.PutI64("env_noise_rng", RngWords(es.noise_rng));
  ar.PutI64("loop", std::vector<int64_t>{t_, ep_length_});
  ar.PutF64("loop_return", std::vector<double>{ep_return_});
  ar.PutF32("loop_obs", obs_);
  ar.PutI64("action_rng", RngWords(action_rng_.state()));
  ar.PutI64("sample_rng", RngWords(sample_rng_.state()));
  // Records.
  std::vector<int64_t> ep_i;
  std::vector<double> ep_r;
  for (const EpisodeRecord& e : episodes_) {
    ep_i.insert(ep_i.end(), {e.step, e.length, e.terminated ? 1 : 0});
    ep_r.push_back(e.ret);
  }
  ar.PutI64("episodes_i", ep_i);
  ar.PutF64("episodes_r", ep_r);
  std::vector<int64_t> ev_i;
  std::vector<double> ev_r;
  for (const EvalResult& e : evals_) {
    ev_i.push_back(e.step);
    ev_i.push_back(static_cast<int64_t>(e.returns.size()));
    for (size_t k = 0; k < e.returns.size(); ++k) {
      ev_i.push_back(e.lengths[k]);
      ev_r.push_back(e.returns[k]);
    }
  }
  ar.PutI64("evals_i", ev_i);
  ar.PutF64("evals_r", ev_r);
  std::vector<double> lr;
  for (const LogRow& r : log_rows_) {
    lr.insert(lr.end(), {static_cast<double>(r.step), r.time_s, r.fps, static_cast<double>(r.episodes), r.ep_rew_mean,
                         r.ep_len_mean, static_cast<double>(r.n_updates), r.train.critic_loss, r.train.actor_loss,
                         r.train.alpha, r.train.alpha_loss, r.train.q_mean, r.train.entropy});
  }
  ar.PutF64("log_rows", lr);
  const UpdateStats& u = last_update_;
  ar.PutF64("last_update", std::vector<double>{u.critic_loss, u.actor_loss, u.alpha, u.alpha_loss, u.q_mean, u.entropy});
  // Written whole by rename: a kill or a full disk during the save leaves
  // the previous checkpoint intact.
  WriteFileAtomic(path, ar.Serialize());
}

namespace {

// Reads a checkpoint archive and its config; UnreadableCheckpoint on failure.
TrainConfig OpenCheckpoint(const std::string& path, TensorArchive& ar) {
  if (!std::filesystem::exists(path)) throw std::invalid_argument("no checkpoint at '" + path + "'");
  try {
    ar = TensorArchive::ReadFile(path);
    if (ar.kind() != "checkpoint") throw ArchiveError("'" + path + "' is an obspace " + ar.kind() + ", not a checkpoint");
    return FromYaml(ar.Text("config"));
  } catch (const ArchiveError& e) {
    throw UnreadableCheckpoint(e.what());
  } catch (const std::exception& e) {
    throw UnreadableCheckpoint("'" + path + "' has an unreadable config: " + e.what());
  }
}

}  // namespace

TrainConfig ReadCheckpointConfig(const std::string& path) {
  TensorArchive ar;
  return OpenCheckpoint(path, ar);
}

std::string SetAsideCheckpoint(const std::string& path) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", std::gmtime(&now));
  const std::string aside = path + ".unreadable-" + stamp;
  std::error_code ec;
  std::filesystem::rename(path, aside, ec);
  if (ec) throw std::runtime_error("cannot move '" + path + "' aside to '" + aside + "': " + ec.message());
  return aside;
}

void SacLearner::LoadCheckpoint(const std::string& path) {
  TensorArchive ar;
  const TrainConfig saved = OpenCheckpoint(path, ar);
  if (saved.task != cfg_.task || saved.space != cfg_.space || saved.history != cfg_.history ||
      saved.sac.hidden != cfg_.sac.hidden) {
    throw std::invalid_argument("checkpoint '" + path + "' was made for task " + saved.task + ", space " +
                                saved.space + "; this run is task " + cfg_.task + ", space " + cfg_.space);
  }
  try {
    RestoreFrom(ar, path);
  } catch (const std::exception& e) {
    // Missing or inconsistent entries in an intact archive of this very run
    // (its config matched above): as good as torn.
    throw UnreadableCheckpoint("'" + path + "' is not a whole obspace checkpoint (" + e.what() + ")");
  }
}

void SacLearner::RestoreFrom(const TensorArchive& ar, const std::string& path) {
  GetBackend(ar, *backend_);
  // Replay buffer: put the rows rows back in time order. The capacity may
  // differ from the rows run's (it is min(buffer_size, total_steps), and a
  // resumed run may train longer): keep the newest rows that fit.
  auto& rb = *buffer_;
  const auto cursor = ar.I64("rb_cursor");
  const auto r_obs = ar.F32("rb_obs");
  const auto r_next = ar.F32("rb_next_obs");
  const auto r_act = ar.F32("rb_actions");
  const auto r_rew = ar.F32("rb_rewards");
  const auto r_term = ar.F32("rb_terminated");
  const int64_t rows = static_cast<int64_t>(r_rew.size());
  const int64_t od = rb.obs_dim(), ad = rb.act_dim();
  if (static_cast<int64_t>(r_obs.size()) != rows * od || static_cast<int64_t>(r_act.size()) != rows * ad) {
    throw std::invalid_argument("checkpoint '" + path + "' has a replay buffer of other dimensions");
  }
  const int64_t rows_pos = cursor.at(0);
  const bool rows_full = cursor.at(1) != 0;
  // Same capacity: the physical layout and cursor as rows, so minibatch
  // indices (and thus the whole run) match an uninterrupted one exactly.
  const bool same_layout = rows <= rb.capacity() && (!rows_full || rows == rb.capacity());
  const int64_t keep = std::min<int64_t>(rows, rb.capacity());
  for (int64_t k = 0; k < keep; ++k) {
    // k-th oldest kept row; the oldest rows row is at rows_pos when the ring was full.
    const int64_t age = rows - keep + k;
    const int64_t src = same_layout ? k : (rows_full ? (rows_pos + age) % rows : age);
    std::copy_n(r_obs.begin() + src * od, od, rb.obs().begin() + k * od);
    std::copy_n(r_next.begin() + src * od, od, rb.next_obs().begin() + k * od);
    std::copy_n(r_act.begin() + src * ad, ad, rb.actions().begin() + k * ad);
    rb.rewards()[k] = r_rew[src];
    rb.terminated()[k] = r_term[src];
  }
  if (same_layout) {
    rb.set_cursor(rows_pos, rows_full);
  } else {
    rb.set_cursor(keep % rb.capacity(), keep == rb.capacity());
  }
  EnvState es;
  es.qpos = ar.F64("env_qpos");
  es.qvel = ar.F64("env_qvel");
  es.act = ar.F64("env_act");
  es.qacc_warmstart = ar.F64("env_warmstart");
  es.time = ar.F64("env_time").at(0);
  es.rng = ToRng(ar.I64("env_rng"));
  auto counters = ar.I64("env_counters");
  es.elapsed_steps = counters.at(0);
  es.needs_reset = counters.at(1) != 0;
  es.frame = counters.at(2);
  es.observation = ar.F32("env_obs");
  es.prev_action = ar.F32("env_prev_action");
  es.contact_count = ar.F32("env_contact_count");
  es.noise_rng = ToRng(ar.I64("env_noise_rng"));
  env_->RestoreState(es);
  auto loop = ar.I64("loop");
  t_ = loop.at(0);
  ep_length_ = loop.at(1);
  ep_return_ = ar.F64("loop_return").at(0);
  obs_ = ar.F32("loop_obs");
  action_rng_.set_state(ToRng(ar.I64("action_rng")));
  sample_rng_.set_state(ToRng(ar.I64("sample_rng")));
  episodes_.clear();
  auto ep_i = ar.I64("episodes_i");
  auto ep_r = ar.F64("episodes_r");
  if (ep_i.size() != 3 * ep_r.size()) throw ArchiveError("episodes_i and episodes_r disagree in length");
  for (size_t k = 0; k < ep_r.size(); ++k) episodes_.push_back({ep_i[3 * k], ep_r[k], ep_i[3 * k + 1], ep_i[3 * k + 2] != 0});
  evals_.clear();
  auto ev_i = ar.I64("evals_i");
  auto ev_r = ar.F64("evals_r");
  size_t pi = 0, pr = 0;
  while (pi < ev_i.size()) {
    EvalResult e;
    e.step = ev_i[pi++];
    const int64_t n = ev_i[pi++];
    for (int64_t k = 0; k < n; ++k) {
      e.lengths.push_back(ev_i[pi++]);
      e.returns.push_back(ev_r[pr++]);
    }
    MeanStd(e.returns, e.mean, e.std);
    e.mean_length = n ? std::accumulate(e.lengths.begin(), e.lengths.end(), 0.0) / n : 0.0;
    evals_.push_back(std::move(e));
  }
  log_rows_.clear();
  auto lr = ar.F64("log_rows");
  for (size_t k = 0; k + 13 <= lr.size(); k += 13) {
    LogRow r;
    r.step = static_cast<int64_t>(lr[k]);
    r.time_s = lr[k + 1];
    r.fps = lr[k + 2];
    r.episodes = static_cast<int64_t>(lr[k + 3]);
    r.ep_rew_mean = lr[k + 4];
    r.ep_len_mean = lr[k + 5];
    r.n_updates = static_cast<int64_t>(lr[k + 6]);
    r.train = {lr[k + 7], lr[k + 8], lr[k + 9], lr[k + 10], lr[k + 11], lr[k + 12]};
    log_rows_.push_back(r);
  }
  auto u = ar.F64("last_update");
  last_update_ = {u.at(0), u.at(1), u.at(2), u.at(3), u.at(4), u.at(5)};
}

}  // namespace obspace
