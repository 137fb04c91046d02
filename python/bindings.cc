// The Python core (`obspace._core`): obspace's Env, its observation layout
// and the model facts, as a thin pybind11 layer. python/obspace/ wraps it in
// the Gymnasium API; everything here is a direct call into the C++ library.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/deploy/deploy.h"
#include "obspace/env/env.h"
#include "obspace/render/render.h"
#include "obspace/env/space_on_task.h"
#include "obspace/obs/space.h"
#include "obspace/rl/backend.h"
#include "obspace/rl/config.h"
#include "obspace/sim/model.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/rng.h"

namespace py = pybind11;

namespace obspace {
namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// A new float32 array holding v.
FloatArray Copy(std::span<const float> v) {
  FloatArray out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

// One Env with its task and space, as Python holds it.
class CoreEnv {
 public:
  CoreEnv(const std::string& task, const std::string& space, int history, const std::string& model) {
    InstallMujocoHandlers();
    task_ = TaskModel::Load(task, model);
    SpaceSpec spec = ParseSpaceOnTask(space, *task_);
    if (history < 0 || history > kMaxHistory) {
      throw py::value_error("history=" + std::to_string(history) + " must be in 0.." + std::to_string(kMaxHistory) +
                            " (0 = as in the space)");
    }
    if (history > 0) spec.history = history;
    space_text_ = spec.Canonical().ToString();
    space_ = ObservationSpace::Build(*task_, spec.Canonical());
    env_ = std::make_unique<Env>(task_, space_);
  }

  FloatArray Reset(std::optional<uint64_t> seed) { return Copy(env_->Reset(seed)); }

  py::tuple Step(const FloatArray& action) {
    const int nu = env_->action_dim();
    if (action.ndim() != 1 || action.shape(0) != nu) {
      std::string shape = "(";
      for (py::ssize_t i = 0; i < action.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(action.shape(i));
      shape += action.ndim() == 1 ? ",)" : ")";
      throw py::value_error("action has shape " + shape + "; task '" + task_->spec().name + "' needs shape (" +
                            std::to_string(nu) + ",)");
    }
    StepResult r;
    {
      // The simulation does not touch Python objects.
      py::gil_scoped_release release;
      r = env_->Step(std::span<const float>(action.data(), static_cast<size_t>(nu)));
    }
    py::dict info;
    py::dict terms;
    for (int k = 0; k < r.info.num_reward_terms; ++k) terms[r.info.reward_terms[k].name] = r.info.reward_terms[k].value;
    info["reward_terms"] = terms;
    info["x_position"] = r.info.x_position;
    info["x_velocity"] = r.info.x_velocity;
    info["unstable"] = r.info.unstable;
    if (r.info.mujoco_warning >= 0) info["mujoco_warning"] = MujocoWarningName(r.info.mujoco_warning);
    return py::make_tuple(Copy(r.observation), r.reward, r.terminated, r.truncated, info);
  }

  // Each slice of the observation: name, lag, offset, size, labels.
  py::list Layout() const {
    py::list out;
    for (const ChannelSlice& s : space_->layout()) {
      py::dict d;
      d["name"] = s.channel;
      d["lag"] = s.lag;
      d["offset"] = s.offset;
      d["size"] = s.size;
      d["labels"] = s.labels;
      d["hardware"] = s.def ? s.def->hardware : true;
      out.append(d);
    }
    return out;
  }

  // Per-dimension nominal bounds of the observation (the channels' own).
  std::pair<std::vector<float>, std::vector<float>> ObsBounds() const {
    std::vector<float> lo(space_->dim(), -INFINITY), hi(space_->dim(), INFINITY);
    for (const ChannelSlice& s : space_->layout()) {
      if (s.def == nullptr) {  // the action history: the actuators' ranges
        for (int k = 0; k < s.size; ++k) {
          lo[s.offset + k] = static_cast<float>(ActionLow()[k]);
          hi[s.offset + k] = static_cast<float>(ActionHigh()[k]);
        }
        continue;
      }
      for (int k = 0; k < s.size; ++k) {
        lo[s.offset + k] = static_cast<float>(s.def->lo);
        hi[s.offset + k] = static_cast<float>(s.def->hi);
      }
    }
    return {lo, hi};
  }

  std::vector<double> ActionLow() const { return ActionBound(0); }
  std::vector<double> ActionHigh() const { return ActionBound(1); }

  FloatArray SetState(const py::array_t<double, py::array::c_style | py::array::forcecast>& qpos,
                      const py::array_t<double, py::array::c_style | py::array::forcecast>& qvel) {
    if (qpos.ndim() != 1 || qvel.ndim() != 1) {
      throw py::value_error("set_state needs 1-d qpos and qvel arrays (got " + std::to_string(qpos.ndim()) +
                            "-d and " + std::to_string(qvel.ndim()) + "-d)");
    }
    try {
      return Copy(env_->SetState(std::span<const double>(qpos.data(), static_cast<size_t>(qpos.shape(0))),
                                 std::span<const double>(qvel.data(), static_cast<size_t>(qvel.shape(0)))));
    } catch (const std::logic_error& e) {
      if (dynamic_cast<const std::invalid_argument*>(&e)) throw py::value_error(e.what());
      throw std::runtime_error("set_state() before reset(): call reset() first");
    }
  }

  py::array_t<double> Qpos() const { return Doubles(env_->data().qpos, env_->model().nq); }
  py::array_t<double> Qvel() const { return Doubles(env_->data().qvel, env_->model().nv); }

  int obs_dim() const { return env_->obs_dim(); }
  int action_dim() const { return env_->action_dim(); }
  double dt() const { return task_->dt(); }
  int max_episode_steps() const { return task_->spec().max_episode_steps; }
  std::string task_name() const { return task_->spec().name; }
  std::string gym_id() const { return task_->spec().gym_id; }
  std::string space_text() const { return space_text_; }
  std::vector<std::string> labels() const { return space_->Labels(); }
  int64_t elapsed_steps() const { return env_->elapsed_steps(); }

  // The same episode loop in C++ only (bench/python_env_bench.py's baseline):
  // `steps` env steps with the given actions (rows, cycled), reset on episode
  // end; returns the seconds taken.
  // The current state as an (height, width, 3) uint8 frame (Gymnasium's
  // rgb_array); the renderer is made on first use and again on a new size or camera.
  py::array_t<uint8_t> Render(int width, int height, const std::string& camera) {
    if (!renderer_ || renderer_->options().width != width || renderer_->options().height != height ||
        renderer_->options().camera != camera) {
      renderer_.reset();
      renderer_ = std::make_unique<Renderer>(env_->model(), RenderOptions{width, height, camera});
    }
    Frame f;
    {
      py::gil_scoped_release release;
      f = renderer_->Render(env_->data());
    }
    py::array_t<uint8_t> out({static_cast<py::ssize_t>(f.height), static_cast<py::ssize_t>(f.width),
                              static_cast<py::ssize_t>(3)});
    std::copy(f.rgb.begin(), f.rgb.end(), out.mutable_data());
    return out;
  }

  double TimeCppSteps(const FloatArray& actions, int64_t steps, uint64_t seed) {
    if (actions.ndim() != 2 || actions.shape(1) != env_->action_dim()) {
      throw py::value_error("actions must have shape (n, " + std::to_string(env_->action_dim()) + ")");
    }
    py::gil_scoped_release release;
    const int nu = env_->action_dim();
    const int64_t rows = actions.shape(0);
    env_->Reset(seed);
    const auto t0 = std::chrono::steady_clock::now();
    for (int64_t t = 0; t < steps; ++t) {
      const StepResult r = env_->Step(std::span<const float>(actions.data() + (t % rows) * nu, nu));
      if (r.terminated || r.truncated) env_->Reset();
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  std::vector<double> ActionBound(int side) const {
    const mjModel& m = env_->model();
    std::vector<double> out(m.nu);
    for (int u = 0; u < m.nu; ++u) {
      out[u] = m.actuator_ctrllimited[u] ? m.actuator_ctrlrange[2 * u + side] : (side ? INFINITY : -INFINITY);
    }
    return out;
  }

  static py::array_t<double> Doubles(const mjtNum* v, int n) {
    py::array_t<double> out(n);
    std::copy(v, v + n, out.mutable_data());
    return out;
  }

  std::shared_ptr<const TaskModel> task_;
  std::shared_ptr<const ObservationSpace> space_;
  std::unique_ptr<Env> env_;
  std::unique_ptr<Renderer> renderer_;  // made by the first Render
  std::string space_text_;
};

// One SAC learner (the fused backend) driven update by update from Python,
// for equivalence tests against other implementations (python/tests/
// test_sb3_equivalence.py): its state in and out as LibTorch-ordered flat
// arrays (rl/sac_state.h), and one update on a given minibatch with given
// reparameterization noise (no dropout).
// A trained policy without training code (deploy/deploy.h): obspace.load_policy.
class CorePolicy {
 public:
  explicit CorePolicy(const std::string& path)
      : p_(std::filesystem::is_directory(path) ? DeployedPolicy::Load(path) : DeployedPolicy::LoadFile(path)) {}

  // Actions for a batch of observations (rows); `sensors`: rows are raw
  // sensor values (the deployed input), else the env's observations.
  FloatArray Predict(const FloatArray& obs, bool deterministic, uint64_t seed, bool sensors) const {
    if (obs.ndim() != 2 || obs.shape(1) != p_.obs_dim()) {
      throw std::invalid_argument("observations of shape (" + Shape(obs) + ") for a policy of " +
                                  std::to_string(p_.obs_dim()) + " inputs: give (n, " + std::to_string(p_.obs_dim()) +
                                  ") or (" + std::to_string(p_.obs_dim()) + ",)");
    }
    const py::ssize_t n = obs.shape(0);
    FloatArray out({n, static_cast<py::ssize_t>(p_.act_dim())});
    Rng rng(seed);
    std::vector<float> x(static_cast<size_t>(p_.obs_dim()));
    for (py::ssize_t r = 0; r < n; ++r) {
      const std::span<const float> row(obs.data(r, 0), static_cast<size_t>(p_.obs_dim()));
      const std::span<float> act(out.mutable_data(r, 0), static_cast<size_t>(p_.act_dim()));
      if (sensors) {
        p_.Preprocess(row, x);
        p_.Predict(x, act, deterministic, &rng);
      } else {
        p_.Predict(row, act, deterministic, &rng);
      }
    }
    return out;
  }
  std::string LayoutText() const { return LayoutJson(p_); }
  int obs_dim() const { return p_.obs_dim(); }
  int act_dim() const { return p_.act_dim(); }
  double dt() const { return p_.task()->dt(); }
  std::string task() const { return p_.config().task; }
  std::string space() const { return p_.space()->spec().ToString(); }
  std::string origin() const { return p_.origin(); }
  std::vector<std::string> labels() const { return p_.space()->Labels(); }
  std::vector<std::string> action_names() const { return p_.action_names(); }
  std::vector<float> action_low() const { return Range(0); }
  std::vector<float> action_high() const { return Range(1); }

 private:
  static std::string Shape(const FloatArray& a) {
    std::string s;
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s;
  }
  std::vector<float> Range(int k) const {
    std::vector<float> v;
    const mjModel& m = p_.task()->model();
    for (int a = 0; a < m.nu; ++a) v.push_back(static_cast<float>(m.actuator_ctrlrange[2 * a + k]));
    return v;
  }
  DeployedPolicy p_;
};

class CoreSac {
 public:
  CoreSac(int obs_dim, int act_dim, const std::vector<std::pair<std::string, std::string>>& settings, uint64_t seed) {
    if (obs_dim <= 0 || act_dim <= 0) {
      throw py::value_error("obs_dim=" + std::to_string(obs_dim) + ", act_dim=" + std::to_string(act_dim) +
                            ": both must be positive");
    }
    TrainConfig cfg;
    ApplySacPreset(cfg.sac_preset, cfg.task, cfg.sac);
    for (const auto& [k, v] : settings) SetConfigValue(cfg, k, v);
    if (cfg.sac.dropout != 0.0) throw py::value_error("CoreSac: sac.dropout must be 0 (no masks are taken)");
    backend_ = MakeSacBackend(cfg.sac, obs_dim, act_dim, seed);
    obs_dim_ = obs_dim;
    act_dim_ = act_dim;
  }

  py::dict ExportState() const {
    const SacState s = backend_->ExportState();
    py::dict d;
    d["actor"] = Copy(s.actor);
    d["critic"] = Copy(s.critic);
    d["critic_target"] = Copy(s.critic_target);
    d["actor_m"] = Copy(s.actor_opt.m);
    d["actor_v"] = Copy(s.actor_opt.v);
    d["critic_m"] = Copy(s.critic_opt.m);
    d["critic_v"] = Copy(s.critic_opt.v);
    d["log_alpha"] = s.log_alpha;
    d["num_updates"] = s.num_updates;
    return d;
  }

  // Networks in; optimizer moments reset to none (a fresh Adam, as a fresh
  // SB3 model's), the temperature as given.
  void ImportNetworks(const FloatArray& actor, const FloatArray& critic, const FloatArray& critic_target,
                      float log_alpha) {
    SacState s = backend_->ExportState();
    auto take = [](const FloatArray& a, std::vector<float>& out, const char* what) {
      if (a.ndim() != 1 || static_cast<size_t>(a.shape(0)) != out.size()) {
        throw py::value_error(std::string(what) + " has " + std::to_string(a.size()) + " values; this learner has " +
                              std::to_string(out.size()));
      }
      std::copy(a.data(), a.data() + a.size(), out.begin());
    };
    take(actor, s.actor, "actor");
    take(critic, s.critic, "critic");
    take(critic_target, s.critic_target, "critic_target");
    s.actor_opt = AdamMoments{std::vector<float>(s.actor.size(), 0.0f), std::vector<float>(s.actor.size(), 0.0f), 0};
    s.critic_opt =
        AdamMoments{std::vector<float>(s.critic.size(), 0.0f), std::vector<float>(s.critic.size(), 0.0f), 0};
    s.alpha_opt = AdamMoments{{0.0f}, {0.0f}, 0};
    s.log_alpha = log_alpha;
    s.num_updates = 0;
    backend_->ImportState(s);
  }

  py::dict Update(const FloatArray& obs, const FloatArray& actions, const FloatArray& rewards,
                  const FloatArray& next_obs, const FloatArray& terminated, const FloatArray& eps_cur,
                  const FloatArray& eps_next) {
    const int b = static_cast<int>(rewards.size());
    auto check = [b](const FloatArray& a, int width, const char* what) {
      if (a.size() != static_cast<py::ssize_t>(b) * width) {
        throw py::value_error(std::string(what) + " has " + std::to_string(a.size()) + " values; want " +
                              std::to_string(b) + " x " + std::to_string(width));
      }
    };
    check(obs, obs_dim_, "obs");
    check(next_obs, obs_dim_, "next_obs");
    check(actions, act_dim_, "actions");
    check(terminated, 1, "terminated");
    check(eps_cur, act_dim_, "eps_cur");
    check(eps_next, act_dim_, "eps_next");
    Batch batch;
    batch.Resize(b, obs_dim_, act_dim_);
    auto fill = [](const FloatArray& a, std::vector<float>& out) { out.assign(a.data(), a.data() + a.size()); };
    fill(obs, batch.obs);
    fill(next_obs, batch.next_obs);
    fill(actions, batch.actions);
    fill(rewards, batch.rewards);
    fill(terminated, batch.terminated);
    UpdateNoise noise;
    fill(eps_cur, noise.eps_cur);
    fill(eps_next, noise.eps_next);
    const UpdateStats st = backend_->UpdateWithNoise(batch, noise);
    py::dict d;
    const std::pair<const char*, double> values[] = {{"critic_loss", st.critic_loss}, {"actor_loss", st.actor_loss},
                                                     {"alpha", st.alpha},             {"alpha_loss", st.alpha_loss},
                                                     {"q_mean", st.q_mean},           {"entropy", st.entropy}};
    for (const auto& [name, value] : values) d[name] = value;
    return d;
  }

 private:
  std::unique_ptr<SacBackend> backend_;
  int obs_dim_ = 0, act_dim_ = 0;
};

// The registered tasks and shipped task files: (name, gym id) pairs.
std::vector<std::pair<std::string, std::string>> TaskList() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const TaskDefinition* def : RegisteredTasks()) out.emplace_back(def->spec.name, def->spec.gym_id);
  const std::string shipped = ShippedTaskNameList();
  for (size_t a = 0; a < shipped.size();) {
    size_t b = shipped.find(", ", a);
    if (b == std::string::npos) b = shipped.size();
    const std::string name = shipped.substr(a, b - a);
    out.emplace_back(name, TaskSpecOf(name).gym_id);
    a = b + 2;
  }
  return out;
}

}  // namespace
}  // namespace obspace

PYBIND11_MODULE(_core, m) {
  using obspace::CoreEnv;
  m.doc() = "obspace's C++ core: Env, observation layout and task facts (use the obspace package)";
  // obspace's setup errors are std::invalid_argument / std::runtime_error
  // with one clear line; pybind11 maps them to ValueError / RuntimeError.
  py::class_<CoreEnv>(m, "CoreEnv")
      .def(py::init<const std::string&, const std::string&, int, const std::string&>(), py::arg("task"),
           py::arg("space") = "oai", py::arg("history") = 0, py::arg("model") = "")
      .def("reset", &CoreEnv::Reset, py::arg("seed") = py::none())
      .def("step", &CoreEnv::Step, py::arg("action"))
      .def("layout", &CoreEnv::Layout)
      .def("obs_bounds", &CoreEnv::ObsBounds)
      .def("action_low", &CoreEnv::ActionLow)
      .def("action_high", &CoreEnv::ActionHigh)
      .def("set_state", &CoreEnv::SetState, py::arg("qpos"), py::arg("qvel"))
      .def("qpos", &CoreEnv::Qpos)
      .def("qvel", &CoreEnv::Qvel)
      .def("render", &CoreEnv::Render, py::arg("width") = 480, py::arg("height") = 360, py::arg("camera") = "")
      .def("time_cpp_steps", &CoreEnv::TimeCppSteps, py::arg("actions"), py::arg("steps"), py::arg("seed") = 0)
      .def_property_readonly("obs_dim", &CoreEnv::obs_dim)
      .def_property_readonly("action_dim", &CoreEnv::action_dim)
      .def_property_readonly("dt", &CoreEnv::dt)
      .def_property_readonly("max_episode_steps", &CoreEnv::max_episode_steps)
      .def_property_readonly("task_name", &CoreEnv::task_name)
      .def_property_readonly("gym_id", &CoreEnv::gym_id)
      .def_property_readonly("space_text", &CoreEnv::space_text)
      .def_property_readonly("labels", &CoreEnv::labels)
      .def_property_readonly("elapsed_steps", &CoreEnv::elapsed_steps);
  py::class_<obspace::CoreSac>(m, "CoreSac")
      .def(py::init<int, int, const std::vector<std::pair<std::string, std::string>>&, uint64_t>(),
           py::arg("obs_dim"), py::arg("act_dim"), py::arg("settings"), py::arg("seed") = 0)
      .def("export_state", &obspace::CoreSac::ExportState)
      .def("import_networks", &obspace::CoreSac::ImportNetworks, py::arg("actor"), py::arg("critic"),
           py::arg("critic_target"), py::arg("log_alpha"))
      .def("update", &obspace::CoreSac::Update, py::arg("obs"), py::arg("actions"), py::arg("rewards"),
           py::arg("next_obs"), py::arg("terminated"), py::arg("eps_cur"), py::arg("eps_next"));
  py::class_<obspace::CorePolicy>(m, "CorePolicy")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def("predict", &obspace::CorePolicy::Predict, py::arg("obs"), py::arg("deterministic") = true,
           py::arg("seed") = 0, py::arg("sensors") = false)
      .def("layout_json", &obspace::CorePolicy::LayoutText)
      .def_property_readonly("obs_dim", &obspace::CorePolicy::obs_dim)
      .def_property_readonly("act_dim", &obspace::CorePolicy::act_dim)
      .def_property_readonly("dt", &obspace::CorePolicy::dt)
      .def_property_readonly("task", &obspace::CorePolicy::task)
      .def_property_readonly("space", &obspace::CorePolicy::space)
      .def_property_readonly("origin", &obspace::CorePolicy::origin)
      .def_property_readonly("labels", &obspace::CorePolicy::labels)
      .def_property_readonly("action_names", &obspace::CorePolicy::action_names)
      .def_property_readonly("action_low", &obspace::CorePolicy::action_low)
      .def_property_readonly("action_high", &obspace::CorePolicy::action_high);
  m.def("tasks", &obspace::TaskList, "The registered tasks and shipped task files as (name, gym id) pairs");
#ifdef OBSPACE_CLI_PATH
  m.attr("cli_path") = OBSPACE_CLI_PATH;
#else
  m.attr("cli_path") = "";
#endif
}
