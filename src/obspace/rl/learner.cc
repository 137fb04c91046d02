#include "obspace/rl/learner.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include "obspace/rl/runtime.h"
#include "obspace/rl/sac_archive.h"
#include "obspace/util/provenance.h"
#include "obspace/util/tensor_archive.h"
#include "obspace/util/files.h"

namespace obspace {
SacLearner::SacLearner(const TrainConfig& cfg, std::string run_dir, std::shared_ptr<const TaskModel> task)
    : cfg_(cfg), run_dir_(std::move(run_dir)) {
  if (task) cfg_.task = task->reference();
  Validate(cfg_, /*check_task=*/task == nullptr);
  ConfigureRuntime(cfg_.threads);
  task_ = task ? std::move(task) : TaskModel::Load(cfg_.task);
  space_ = ObservationSpace::Build(*task_, cfg_.space.Canonical());
  // An asymmetric critic observes its own space of the same state; only the
  // training env computes it (evaluation runs the actor alone).
  if (cfg_.critic_space) {
    try {
      critic_space_ = ObservationSpace::Build(*task_, cfg_.critic_space->Canonical());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("critic_space='" + cfg_.critic_space->ToString() + "': " + e.what());
    }
  }
  env_ = std::make_unique<Env>(task_, space_, critic_space_);
  eval_env_ = std::make_unique<Env>(task_, space_);
  // Mask and lasso groups: their inputs (every lag); a mask group has one
  // visibility input after the space's.
  const auto dims_of = [&](const InputGroups& groups, const char* key) {
    std::vector<std::vector<int>> out;
    for (const auto& [name, channels] : groups) {
      std::vector<int> dims;
      for (const std::string& c : channels) {
        const std::vector<int> own = space_->Dims(c);
        if (own.empty()) {
          throw std::invalid_argument(std::string(key) + ": channel '" + c + "' of group '" + name +
                                      "' is not in the space " + cfg_.space.ToString());
        }
        dims.insert(dims.end(), own.begin(), own.end());
      }
      out.push_back(std::move(dims));
    }
    return out;
  };
  mask_dims_ = dims_of(cfg_.mask.groups, "mask_groups");
  lasso_dims_ = dims_of(cfg_.lasso.groups, "lasso_groups");
  for (const std::vector<int>& d : lasso_dims_)
    lasso_tau_.push_back(cfg_.sac.learning_rate * cfg_.lasso.penalty * std::sqrt(static_cast<double>(d.size())));
  visible_.assign(mask_dims_.size(), 1);
  mask_rng_.Seed(cfg_.seed ^ 0x3A5C0DULL);
  const int od = space_->dim() + static_cast<int>(mask_dims_.size()), ad = task_->action_dim(),
            cd = critic_space_ ? critic_space_->dim() : 0;
  backend_ = MakeSacBackend(cfg_.sac, od, ad, cfg_.seed, cd);
  buffer_ = std::make_unique<ReplayBuffer>(std::min(cfg_.sac.buffer_size, cfg_.total_steps), od, ad, cd);
  batch_.Resize(cfg_.sac.batch_size, od, ad, cd);
  action_rng_.Seed(cfg_.seed ^ 0xAC7105ULL);
  sample_rng_.Seed(cfg_.seed ^ 0x5A3B1EULL);
  obs_.resize(od);
  next_obs_.resize(od);
  critic_obs_.resize(cd);
  critic_next_obs_.resize(cd);
  squashed_.resize(ad);
  env_action_.resize(ad);
  auto o = env_->Reset(cfg_.seed);
  std::copy(o.begin(), o.end(), obs_.begin());
  DrawMask();
  ApplyMask(obs_, visible_);
  CopyCriticObservation(critic_obs_);
  auto episodes = std::make_unique<EpisodeLog>();
  auto progress = std::make_unique<ProgressLog>(*episodes);
  auto evals = std::make_unique<EvaluationLog>();
  episodes_ = episodes.get();
  progress_ = progress.get();
  evals_ = evals.get();
  parts_.push_back(std::move(episodes));
  parts_.push_back(std::move(progress));
  parts_.push_back(std::move(evals));
  parts_.push_back(std::make_unique<CheckpointSaver>());
  if (!run_dir_.empty()) {
    std::filesystem::create_directories(run_dir_);
    WriteFileAtomic(run_dir_ + "/config.yaml", ToYaml(cfg_));
  }
}

SacLearner::~SacLearner() = default;

void SacLearner::CopyCriticObservation(std::vector<float>& dst) const {
  if (!critic_space_) return;
  const auto c = env_->critic_observation();
  std::copy(c.begin(), c.end(), dst.begin());
}

void SacLearner::DrawMask() {
  for (uint8_t& v : visible_) v = mask_rng_.Uniform01() >= cfg_.mask.rate;
}

void SacLearner::ApplyMask(std::span<float> obs, const std::vector<uint8_t>& visible) const {
  if (mask_dims_.empty()) return;
  const size_t base = obs.size() - mask_dims_.size();
  for (size_t g = 0; g < mask_dims_.size(); ++g) {
    if (!visible[g])
      for (int d : mask_dims_[g]) obs[d] = 0.0f;
    obs[base + g] = visible[g] ? 1.0f : 0.0f;
  }
}

Policy SacLearner::MaskedPolicy(std::vector<uint8_t> visible) {
  // Its own scratch and padded input, so that it never touches the training loop state.
  auto in = std::make_shared<std::vector<float>>(obs_.size());
  auto sq = std::make_shared<std::vector<float>>(task_->action_dim());
  auto unused = std::make_shared<Rng>(0);
  return [this, in, sq, unused, visible = std::move(visible)](std::span<const float> obs, std::span<float> action) {
    std::copy(obs.begin(), obs.end(), in->begin());
    ApplyMask(*in, visible);
    backend_->Act(*in, true, *unused, *sq);
    ToEnvAction(*sq, action);
  };
}

EvalResult SacLearner::EvaluateMasked(const std::vector<uint8_t>& visible, int episodes, uint64_t seed) {
  if (mask_dims_.empty() || visible.size() != mask_dims_.size()) {
    throw std::invalid_argument("EvaluateMasked: " + std::to_string(visible.size()) + " visibility flags for " +
                                std::to_string(mask_dims_.size()) + " mask groups");
  }
  EvalResult r = EvaluatePolicy(MaskedPolicy(visible), *eval_env_, episodes, seed);
  r.step = t_;
  return r;
}

void SacLearner::ToEnvAction(std::span<const float> a, std::span<float> out) const {
  const mjModel& m = task_->model();
  for (int i = 0; i < m.nu; ++i) {
    const double lo = m.actuator_ctrlrange[2 * i], hi = m.actuator_ctrlrange[2 * i + 1];
    out[i] = static_cast<float>(lo + 0.5 * (a[i] + 1.0) * (hi - lo));
  }
}

Policy SacLearner::DeterministicPolicy() {
  if (!mask_dims_.empty()) return MaskedPolicy(std::vector<uint8_t>(mask_dims_.size(), 1));
  return [this](std::span<const float> obs, std::span<float> action) {
    std::vector<float>& sq = squashed_;
    backend_->Act(obs, /*deterministic=*/true, action_rng_, sq);
    ToEnvAction(sq, action);
  };
}

EvalResult SacLearner::Evaluate(int episodes, uint64_t seed) {
  if (!mask_dims_.empty()) return EvaluateMasked(std::vector<uint8_t>(mask_dims_.size(), 1), episodes, seed);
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
  BeginLearn(cb);
  while (Step(cb)) {
  }
  EndLearn(cb);
  return t_;
}

namespace {

// The callbacks with state under `cb`, their names checked unique.
std::vector<TrainCallback*> StatefulCallbacks(TrainCallback* cb) {
  std::vector<TrainCallback*> out;
  if (cb) cb->Stateful(out);
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (out[i]->StateName() == out[j]->StateName())
        throw std::invalid_argument("two training callbacks keep state under the name '" + out[i]->StateName() +
                                    "'; a run's stateful callbacks need names of their own");
  return out;
}

}  // namespace

void SacLearner::BeginLearn(TrainCallback* cb) {
  for (TrainCallback* c : StatefulCallbacks(cb)) {
    const auto it = callback_states_.find(c->StateName());
    // New to this run: it starts afresh. Handed back already (a second
    // Learn of this learner): its live state is newer than the checkpoint's.
    if (it == callback_states_.end() || !handed_back_.insert(it->first).second) continue;
    try {
      c->LoadState(TensorArchive::Parse(it->second, "the checkpoint's entry callback:" + it->first));
    } catch (const std::exception& e) {
      throw std::invalid_argument("training callback '" + it->first + "' cannot read its state from the checkpoint: " +
                                  e.what());
    }
  }
  for (auto& p : parts_) p->OnBegin(*this);
  // Resumed after the race stopped it (its last checkpoint is at the stop).
  for (const auto& [step, limit] : cfg_.stop_below) {
    if (step <= t_ && RunningMeanReturn(episodes(), step) < limit) stopped_early_ = true;
  }
}

bool SacLearner::Step(TrainCallback* cb) {
  const SacConfig& sc = cfg_.sac;
  if (t_ >= cfg_.total_steps || stopped_early_) return false;
  ProfileClock clock(profile_);
  // Uniform random actions until learning_starts (SB3), then the policy.
  if (t_ < sc.learning_starts) {
    for (float& a : squashed_) a = static_cast<float>(action_rng_.Uniform(-1.0, 1.0));
  } else {
    backend_->Act(obs_, /*deterministic=*/false, action_rng_, squashed_);
  }
  ToEnvAction(squashed_, env_action_);
  clock.Lap(&StepProfile::act);
  const StepResult r = env_->Step(env_action_);
  clock.Lap(&StepProfile::env);
  ++t_;
  ep_return_ += r.reward;
  ++ep_length_;
  std::copy(r.observation.begin(), r.observation.end(), next_obs_.begin());
  ApplyMask(next_obs_, visible_);
  CopyCriticObservation(critic_next_obs_);
  // A time-limit truncation is stored as not terminated, so it bootstraps;
  // an unstable step is dropped (its next state is MuJoCo's reset, not data).
  if (!r.info.unstable) buffer_->Add(obs_, squashed_, r.reward, next_obs_, r.terminated, critic_obs_, critic_next_obs_);
  if (r.terminated || r.truncated) {
    const EpisodeRecord rec{t_, ep_return_, ep_length_, r.terminated};
    for (auto& p : parts_) p->OnEpisode(*this, rec);
    if (cb) cb->OnEpisode(rec);
    ep_return_ = 0.0;
    ep_length_ = 0;
    clock.Lap(&StepProfile::store);
    auto o = env_->Reset();
    std::copy(o.begin(), o.end(), obs_.begin());
    DrawMask();
    ApplyMask(obs_, visible_);
    CopyCriticObservation(critic_obs_);
    clock.Lap(&StepProfile::env);
  } else {
    obs_.swap(next_obs_);
    critic_obs_.swap(critic_next_obs_);
    clock.Lap(&StepProfile::store);
  }
  if (t_ > sc.learning_starts && t_ % sc.train_freq == 0) {
    for (int g = 0; g < sc.gradient_steps; ++g) {
      buffer_->Sample(sample_rng_, batch_);
      clock.Lap(&StepProfile::sample);
      last_update_ = backend_->Update(batch_);
      if (!lasso_dims_.empty()) backend_->ShrinkInputGroups(lasso_dims_, lasso_tau_, /*critics=*/!critic_space_);
      clock.Lap(&StepProfile::update);
      if (profile_) ++profile_->updates;
    }
  }
  for (auto& p : parts_) p->OnStep(*this, cb);
  const bool go_on = !cb || cb->OnStep(t_);
  for (auto& p : parts_) p->AfterStep(*this, cb);
  clock.Lap(&StepProfile::rest);
  if (profile_) ++profile_->steps;
  if (!go_on) return false;
  // The fast search's race: stop here when the episodes so far score below
  // the limit (the same test the search repeats on the stored episodes).
  for (const auto& [step, limit] : cfg_.stop_below) {
    if (step == t_ && RunningMeanReturn(episodes(), t_) < limit) stopped_early_ = true;
  }
  return !stopped_early_ && t_ < cfg_.total_steps;
}

void SacLearner::EndLearn(TrainCallback* cb) {
  for (auto& p : parts_) p->OnEnd(*this, cb);
}

Scores SacLearner::ComputeScores() {
  Scores s;
  s.episodes = static_cast<int64_t>(episodes().size());
  std::vector<double> all, half;
  for (const EpisodeRecord& e : episodes()) {
    all.push_back(e.ret);
    if (2 * e.step > cfg_.total_steps) half.push_back(e.ret);
  }
  double sd = 0.0;
  MeanStd(all, s.all, sd);
  MeanStd(half, s.half, sd);
  if (cfg_.test_episodes > 0) s.test = Evaluate(cfg_.test_episodes, cfg_.seed + kTestSeedOffset).mean;
  return s;
}

void SacLearner::WriteFiles() const {
  if (run_dir_.empty()) return;
  for (const auto& p : parts_) p->WriteFiles(run_dir_);
}

std::vector<ProvenanceSegment> SacLearner::Segments() const {
  std::vector<ProvenanceSegment> segments = earlier_;
  // The engine's GEMM kernel follows the program's line when it is not the
  // OpenBLAS one of runs before 2026-12-19 (their lines are unchanged).
  const std::string engine = backend_->EngineText();
  AppendSegment(segments, {resumed_at_, t_, ProvenanceLine(CurrentProvenance()) + (engine.empty() ? "" : "; " + engine)});
  return segments;
}

std::string SacLearner::ProvenanceRecordLine() const { return ProvenanceRecord(Segments()); }

void SacLearner::SaveCheckpoint(const std::string& path, TrainCallback* cb) const {
  TensorArchive ar("checkpoint");
  PutBackend(ar, *backend_);
  ar.PutText("config", ToYaml(cfg_));
  ar.PutText("provenance", ProvenanceYaml(CurrentProvenance()));
  ar.PutText("provenance_history", SegmentsText(Segments()));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - segment_start_).count();
  ar.PutF64("train_seconds", std::vector<double>{earlier_seconds_ + seconds});
  buffer_->Save(ar);
  env_->Save(ar);
  ar.PutI64("loop", std::vector<int64_t>{t_, ep_length_});
  ar.PutF64("loop_return", std::vector<double>{ep_return_});
  ar.PutF32("loop_obs", obs_);
  if (critic_space_) ar.PutF32("loop_critic_obs", critic_obs_);
  if (!mask_dims_.empty()) {
    ar.PutI64("mask_rng", RngWords(mask_rng_.state()));
    ar.PutI64("loop_visible", std::vector<int64_t>(visible_.begin(), visible_.end()));
  }
  ar.PutI64("action_rng", RngWords(action_rng_.state()));
  ar.PutI64("sample_rng", RngWords(sample_rng_.state()));
  const UpdateStats& u = last_update_;
  ar.PutF64("last_update", std::vector<double>{u.critic_loss, u.actor_loss, u.alpha, u.alpha_loss, u.q_mean, u.entropy});
  for (const auto& p : parts_) p->Save(ar);
  // The callbacks' states now (the last known for one not given here).
  for (TrainCallback* c : StatefulCallbacks(cb)) {
    TensorArchive state("callback");
    c->SaveState(state);
    callback_states_[c->StateName()] = state.Serialize();
    handed_back_.insert(c->StateName());  // this learner's callback holds it live
  }
  for (const auto& [name, bytes] : callback_states_) ar.PutBytes("callback:" + name, bytes);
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
  const auto spaces = [](const TrainConfig& c) {
    return c.space.ToString() + (c.critic_space ? " (critic " + c.critic_space->ToString() + ")" : "") +
           (c.mask.Active() ? " (mask groups " + GroupMaskText(c.mask) + " at rate " + fmt::format("{}", c.mask.rate) + ")"
                            : "") +
           (c.lasso.Active() ? " (lasso groups " + InputGroupsText(c.lasso.groups) + " at penalty " +
                                   fmt::format("{}", c.lasso.penalty) + ")"
                             : "");
  };
  const std::string saved_space = spaces(saved), space = spaces(cfg_);
  if (saved.task != cfg_.task || saved_space != space || saved.sac.hidden != cfg_.sac.hidden) {
    throw std::invalid_argument("checkpoint '" + path + "' was made for task " + saved.task + ", space " +
                                saved_space + "; this run is task " + cfg_.task + ", space " + space);
  }
  try {
    RestoreFrom(ar);
  } catch (const std::exception& e) {
    // Missing or inconsistent entries in an intact archive of this very run
    // (its config matched above): as good as torn.
    throw UnreadableCheckpoint("'" + path + "' is not a whole obspace checkpoint (" + e.what() + ")");
  }
}

void SacLearner::RestoreFrom(const TensorArchive& ar) {
  GetBackend(ar, *backend_);
  buffer_->Load(ar);
  env_->Load(ar);
  const auto loop = ar.I64("loop");
  t_ = loop.at(0);
  ep_length_ = loop.at(1);
  ep_return_ = ar.F64("loop_return").at(0);
  obs_ = ar.F32("loop_obs");
  if (critic_space_) critic_obs_ = ar.F32("loop_critic_obs");
  if (!mask_dims_.empty()) {
    mask_rng_.set_state(RngFromWords(ar.I64("mask_rng")));
    const auto v = ar.I64("loop_visible");
    if (v.size() != visible_.size()) throw std::invalid_argument("loop_visible has another number of mask groups");
    for (size_t g = 0; g < v.size(); ++g) visible_[g] = v[g] != 0;
  }
  action_rng_.set_state(RngFromWords(ar.I64("action_rng")));
  sample_rng_.set_state(RngFromWords(ar.I64("sample_rng")));
  const auto u = ar.F64("last_update");
  last_update_ = {u.at(0), u.at(1), u.at(2), u.at(3), u.at(4), u.at(5)};
  for (auto& p : parts_) p->Load(ar);
  callback_states_.clear();
  handed_back_.clear();
  for (const std::string& name : ar.Names()) {
    if (name.rfind("callback:", 0) == 0) callback_states_[name.substr(9)] = ar.Bytes(name);
  }
  // Who trained the steps so far: checkpoints before 2026-12-18 name only
  // the program that saved them last. An unreadable history costs the
  // record its earlier programs, never the checkpoint.
  earlier_.clear();
  try {
    if (ar.Has("provenance_history")) {
      earlier_ = ParseSegments(ar.Text("provenance_history"));
    } else if (ar.Has("provenance")) {
      const YAML::Node p = YAML::Load(ar.Text("provenance"));
      Provenance saver;
      saver.obspace = p["obspace"].as<std::string>("unknown");
      saver.commit = p["commit"].as<std::string>("unknown");
      saver.mujoco = p["mujoco"].as<std::string>("unknown");
      saver.blas = p["blas"].as<std::string>("unknown");
      earlier_ = {{-1, t_, ProvenanceLine(saver)}};
    }
  } catch (const std::exception& e) {
    std::string why = e.what();
    for (char& c : why)
      if (c == '\n' || c == '\r') c = ' ';
    earlier_ = {{-1, t_, "unknown (unreadable provenance in the checkpoint: " + why + ")"}};
  }
  resumed_at_ = t_;
  earlier_seconds_ = ar.Has("train_seconds") ? ar.F64("train_seconds").at(0) : 0.0;
  segment_start_ = std::chrono::steady_clock::now();
}

}  // namespace obspace
