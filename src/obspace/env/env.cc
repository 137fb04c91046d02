#include "obspace/env/env.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "obspace/util/tensor_archive.h"

namespace obspace {
namespace {

bool AllFinite(const mjtNum* x, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

void CopyOut(const mjtNum* src, int n, std::vector<double>& dst) { dst.assign(src, src + n); }

void CopyIn(const std::vector<double>& src, int n, mjtNum* dst, const char* what) {
  if (static_cast<int>(src.size()) != n) {
    throw std::invalid_argument(std::string("EnvState.") + what + " has " +
                                std::to_string(src.size()) + " entries, the model needs " +
                                std::to_string(n));
  }
  std::memcpy(dst, src.data(), sizeof(mjtNum) * n);
}

}  // namespace

const char* MujocoWarningName(int warning) {
  static const char* const kNames[mjNWARNING] = {
      "mjWARN_INERTIA", "mjWARN_CONTACTFULL", "mjWARN_CNSTRFULL", "mjWARN_VGEOMFULL",
      "mjWARN_BADQPOS", "mjWARN_BADQVEL",     "mjWARN_BADQACC",   "mjWARN_BADCTRL"};
  return (warning >= 0 && warning < mjNWARNING) ? kNames[warning] : "none";
}

Env::Env(std::shared_ptr<const TaskModel> task, std::shared_ptr<const ObservationSpace> space,
         std::shared_ptr<const ObservationSpace> critic_space)
    : task_(std::move(task)),
      space_(space ? std::move(space) : ObservationSpace::Build(*task_, ParseSpaceSpec("oai"))),
      data_(MakeData(&task_->model())),
      critic_space_(std::move(critic_space)) {
  for (const ObservationSpace* s : {space_.get(), critic_space_.get()}) {
    if (s && s->info().task != &task_->rules()) {
      throw std::invalid_argument(std::string(s == space_.get() ? "observation" : "critic") +
                                  " space was built for another task model than '" + task_->spec().name + "'");
    }
  }
  space_->InitRuntime(obs_rt_);
  obs_.assign(space_->dim(), 0.0f);
  if (critic_space_) {
    critic_space_->InitRuntime(critic_rt_);
    critic_obs_.assign(critic_space_->dim(), 0.0f);
  }
}

std::span<const float> Env::Reset(std::optional<uint64_t> seed) {
  if (seed) {
    rng_.Seed(*seed);
    obs_rt_.noise_rng.Seed(*seed ^ 0x6E6F697365ULL);  // the noise probe's own stream
    obs_rt_.corruption_rng.Seed(*seed ^ 0x636F727275ULL);  // the channels' corruption
    // The critic's view has streams of its own (a corrupted critic space
    // never shifts the actor's draws).
    critic_rt_.noise_rng.Seed(*seed ^ 0x63726E6F697365ULL);
    critic_rt_.corruption_rng.Seed(*seed ^ 0x6372636F727275ULL);
  }
  const mjModel& m = model();
  mj_resetData(&m, data_.get());
  task_->rules().ApplyResetNoise(m, *data_, rng_);
  mj_forward(&m, data_.get());
  elapsed_steps_ = 0;
  needs_reset_ = false;
  return ObserveFirst();
}

std::span<const float> Env::ObserveFirst() {
  const mjModel& m = model();
  forward_position_ = task_->rules().ForwardPosition(m, *data_);
  space_->Refresh(m, *data_);
  space_->Reset(m, *data_, obs_rt_, obs_);
  if (critic_space_) {
    critic_space_->Refresh(m, *data_);
    critic_space_->Reset(m, *data_, critic_rt_, critic_obs_);
  }
  return obs_;
}

std::span<const float> Env::SetState(std::span<const double> qpos, std::span<const double> qvel) {
  const mjModel& m = model();
  if (elapsed_steps_ == 0 && needs_reset_) {
    throw std::logic_error("Env::SetState before the first Reset(): reset the env first");
  }
  if (static_cast<int>(qpos.size()) != m.nq || static_cast<int>(qvel.size()) != m.nv) {
    throw std::invalid_argument("set_state got qpos of " + std::to_string(qpos.size()) + " and qvel of " +
                                std::to_string(qvel.size()) + " values; task '" + task_->spec().name +
                                "' has nq = " + std::to_string(m.nq) + ", nv = " + std::to_string(m.nv));
  }
  mjData* d = data_.get();
  std::copy(qpos.begin(), qpos.end(), d->qpos);
  std::copy(qvel.begin(), qvel.end(), d->qvel);
  mj_forward(&m, d);
  needs_reset_ = false;
  return ObserveFirst();
}

StepResult Env::Step(std::span<const float> action) {
  if (needs_reset_) throw std::logic_error("Env::Step called before Reset() or after the episode ended");
  const mjModel& m = model();
  mjData* d = data_.get();
  if (static_cast<int>(action.size()) != m.nu) {
    throw std::invalid_argument("action has " + std::to_string(action.size()) +
                                " entries, task '" + task_->spec().name + "' needs " +
                                std::to_string(m.nu));
  }

  // Gymnasium writes the action to ctrl unclipped; ctrllimited actuators clamp.
  for (int i = 0; i < m.nu; ++i) d->ctrl[i] = action[i];
  const double x_before = forward_position_;
  // Zero MuJoCo's warning counters so any warning raised in this step is seen.
  std::memset(d->warning, 0, sizeof(d->warning));
  for (int k = 0; k < task_->spec().frame_skip; ++k) mj_step(&m, d);
  // Gymnasium calls mj_rnePostConstraint here to fill cacc / cfrc_*; rewards
  // never read those fields and it changes no state, so only observation
  // spaces with acceleration channels run it (ObservationSpace::Refresh).
  ++elapsed_steps_;

  StepResult r;
  forward_position_ = task_->rules().ForwardPosition(m, *d);
  r.info.x_position = forward_position_;
  r.info.x_velocity = (forward_position_ - x_before) / task_->dt();

  int warning = -1;
  for (int w = 0; w < mjNWARNING && warning < 0; ++w)
    if (d->warning[w].number > 0) warning = w;
  if (warning >= 0 || !AllFinite(d->qpos, m.nq) || !AllFinite(d->qvel, m.nv) ||
      !AllFinite(d->qacc, m.nv)) {
    // Instability is data: count it, warn, end the episode.
    ++unstable_count_;
    spdlog::warn("{}: unstable simulation at step {} ({}); episode ended", task_->spec().name,
                 elapsed_steps_, warning >= 0 ? MujocoWarningName(warning) : "non-finite state");
    r.info.unstable = true;
    r.info.mujoco_warning = warning;
    r.info.x_velocity = 0.0;
    r.truncated = true;
    needs_reset_ = true;
    space_->Observe(m, *d, obs_rt_, action, obs_);
    for (float& v : obs_)
      if (!std::isfinite(v)) v = 0.0f;
    if (critic_space_) {
      critic_space_->Observe(m, *d, critic_rt_, action, critic_obs_);
      for (float& v : critic_obs_)
        if (!std::isfinite(v)) v = 0.0f;
    }
    r.observation = obs_;
    return r;
  }

  // Contact forces (cfrc_ext) for tasks that read them, as Gym's do_simulation.
  if (task_->rules().NeedsRnePostConstraint()) mj_rnePostConstraint(&m, d);
  const StepContext ctx{action, task_->dt()};
  const StepOutcome out = task_->rules().Evaluate(m, *d, ctx, r.info);
  r.reward = out.reward;
  r.terminated = out.terminated;
  r.truncated = elapsed_steps_ >= task_->spec().max_episode_steps;
  needs_reset_ = r.terminated || r.truncated;
  // Rewards read mjData as Gymnasium does; the observation then refreshes what
  // its channels need (docs/observations.md).
  space_->Refresh(m, *d);
  space_->Observe(m, *d, obs_rt_, action, obs_);
  // The critic's view of the same state (Refresh recomputes from qpos/qvel
  // only, so the actor's observation is unchanged by it).
  if (critic_space_) {
    critic_space_->Refresh(m, *d);
    critic_space_->Observe(m, *d, critic_rt_, action, critic_obs_);
  }
  r.observation = obs_;
  return r;
}

EnvState Env::SaveState() const {
  const mjModel& m = model();
  const mjData* d = data_.get();
  EnvState s;
  CopyOut(d->qpos, m.nq, s.qpos);
  CopyOut(d->qvel, m.nv, s.qvel);
  CopyOut(d->act, m.na, s.act);
  CopyOut(d->qacc_warmstart, m.nv, s.qacc_warmstart);
  s.time = d->time;
  s.rng = rng_.state();
  s.elapsed_steps = elapsed_steps_;
  s.needs_reset = needs_reset_;
  s.observation = obs_;
  s.prev_action = obs_rt_.prev_action;
  s.contact_count = obs_rt_.contact_count;
  s.frame = obs_rt_.frame;
  s.noise_rng = obs_rt_.noise_rng.state();
  s.forward_position = forward_position_;
  s.corruption = obs_rt_.corruption;
  s.corruption_rng = obs_rt_.corruption_rng.state();
  if (critic_space_) {
    s.critic_observation = critic_obs_;
    s.critic_runtime = critic_rt_;
  }
  return s;
}

void Env::RestoreState(const EnvState& s) {
  const mjModel& m = model();
  mjData* d = data_.get();
  if (s.observation.size() != obs_.size() || s.prev_action.size() != obs_rt_.prev_action.size() ||
      s.contact_count.size() != obs_rt_.contact_count.size() || s.corruption.size() != obs_rt_.corruption.size()) {
    throw std::invalid_argument("EnvState is of another observation space: observation " +
                                std::to_string(s.observation.size()) + " vs " + std::to_string(obs_.size()) +
                                " entries, corruption state " + std::to_string(s.corruption.size()) + " vs " +
                                std::to_string(obs_rt_.corruption.size()));
  }
  const ObsRuntime& cr = s.critic_runtime;
  if (s.critic_observation.size() != critic_obs_.size() || cr.prev_action.size() != critic_rt_.prev_action.size() ||
      cr.contact_count.size() != critic_rt_.contact_count.size() || cr.corruption.size() != critic_rt_.corruption.size()) {
    throw std::invalid_argument("EnvState is of another critic space: critic observation " +
                                std::to_string(s.critic_observation.size()) + " vs " +
                                std::to_string(critic_obs_.size()) + " entries");
  }
  mj_resetData(&m, d);
  CopyIn(s.qpos, m.nq, d->qpos, "qpos");
  CopyIn(s.qvel, m.nv, d->qvel, "qvel");
  CopyIn(s.act, m.na, d->act, "act");
  d->time = s.time;
  mj_forward(&m, d);
  space_->Refresh(m, *d);
  // Set the solver warm start after mj_forward so it is exactly the saved one.
  CopyIn(s.qacc_warmstart, m.nv, d->qacc_warmstart, "qacc_warmstart");
  rng_.set_state(s.rng);
  elapsed_steps_ = s.elapsed_steps;
  needs_reset_ = s.needs_reset;
  obs_ = s.observation;
  obs_rt_.prev_action = s.prev_action;
  obs_rt_.contact_count = s.contact_count;
  obs_rt_.frame = s.frame;
  obs_rt_.noise_rng.set_state(s.noise_rng);
  obs_rt_.corruption = s.corruption;
  obs_rt_.corruption_rng.set_state(s.corruption_rng);
  if (critic_space_) {
    critic_obs_ = s.critic_observation;
    critic_rt_ = s.critic_runtime;
  }
  // A state-based forward coordinate follows the restored state (also when
  // a caller edited qpos); a Cartesian one is the saved reading.
  forward_position_ = task_->rules().ForwardPositionIsState() ? task_->rules().ForwardPosition(m, *d) : s.forward_position;
}

void Env::Save(TensorArchive& ar) const {
  const EnvState es = SaveState();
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
  ar.PutF64("env_forward", std::vector<double>{es.forward_position});
  ar.PutF32("env_corruption", es.corruption);
  ar.PutI64("env_corruption_rng", RngWords(es.corruption_rng));
  if (critic_space_) {
    const ObsRuntime& cr = es.critic_runtime;
    ar.PutF32("env_critic_obs", es.critic_observation);
    ar.PutF32("env_critic_prev_action", cr.prev_action);
    ar.PutF32("env_critic_contact_count", cr.contact_count);
    ar.PutI64("env_critic_frame", std::vector<int64_t>{cr.frame});
    ar.PutI64("env_critic_noise_rng", RngWords(cr.noise_rng.state()));
    ar.PutF32("env_critic_corruption", cr.corruption);
    ar.PutI64("env_critic_corruption_rng", RngWords(cr.corruption_rng.state()));
  }
}

void Env::Load(const TensorArchive& ar) {
  EnvState es;
  es.qpos = ar.F64("env_qpos");
  es.qvel = ar.F64("env_qvel");
  es.act = ar.F64("env_act");
  es.qacc_warmstart = ar.F64("env_warmstart");
  es.time = ar.F64("env_time").at(0);
  es.rng = RngFromWords(ar.I64("env_rng"));
  const auto counters = ar.I64("env_counters");
  es.elapsed_steps = counters.at(0);
  es.needs_reset = counters.at(1) != 0;
  es.frame = counters.at(2);
  es.observation = ar.F32("env_obs");
  es.prev_action = ar.F32("env_prev_action");
  es.contact_count = ar.F32("env_contact_count");
  es.noise_rng = RngFromWords(ar.I64("env_noise_rng"));
  // Checkpoints before task files had no entry: the built-in tasks' forward
  // coordinate is qpos[0], part of the state.
  es.forward_position = ar.Has("env_forward") ? ar.F64("env_forward").at(0) : es.qpos.at(0);
  // Older checkpoints: no corrupted channels.
  if (ar.Has("env_corruption")) {
    es.corruption = ar.F32("env_corruption");
    es.corruption_rng = RngFromWords(ar.I64("env_corruption_rng"));
  }
  if (critic_space_) {
    // A checkpoint of a run without a critic space has no such entries: the
    // archive's error names the missing one.
    ObsRuntime& cr = es.critic_runtime;
    es.critic_observation = ar.F32("env_critic_obs");
    cr.prev_action = ar.F32("env_critic_prev_action");
    cr.contact_count = ar.F32("env_critic_contact_count");
    cr.frame = ar.I64("env_critic_frame").at(0);
    cr.noise_rng.set_state(RngFromWords(ar.I64("env_critic_noise_rng")));
    cr.corruption = ar.F32("env_critic_corruption");
    cr.corruption_rng.set_state(RngFromWords(ar.I64("env_critic_corruption_rng")));
  }
  RestoreState(es);
}

}  // namespace obspace
