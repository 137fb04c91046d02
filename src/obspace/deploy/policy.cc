// DeployedPolicy: a policy file read into plain layers, its folder resolved
// (run, trial, search), and its observation contract.
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "obspace/deploy/deploy.h"
#include "obspace/study/executor.h"
#include "obspace/study/store.h"
#include "obspace/util/tensor_archive.h"
#include "obspace/util/yaml.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

bool HasPolicyFile(const fs::path& dir) {
  return fs::exists(dir / "policy.ckpt") || fs::exists(dir / "checkpoint.ckpt");
}

std::string PolicyFileOf(const fs::path& dir) {
  return fs::exists(dir / "policy.ckpt") ? (dir / "policy.ckpt").string() : (dir / "checkpoint.ckpt").string();
}

// Every search job folder (one holding result.yaml) under a search folder.
std::vector<fs::path> SearchJobs(const fs::path& root) {
  std::vector<fs::path> jobs;
  std::error_code ec;
  if (!fs::is_directory(root / "searches")) return jobs;
  for (auto it = fs::recursive_directory_iterator(root / "searches", ec); it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (ec) break;
    if (it->is_regular_file() && it->path().filename() == "result.yaml") jobs.push_back(it->path().parent_path());
  }
  std::sort(jobs.begin(), jobs.end());
  return jobs;
}

// The folder of a search job's selected space's trained candidate: the
// store's finished trial of that task, seed and space whose folder still
// holds its checkpoint (the longest trained, if several).
std::string SelectedPolicyFolder(const fs::path& job) {
  fs::path root = job;
  while (!root.empty() && root != root.parent_path() && !fs::exists(root / "search.yaml")) root = root.parent_path();
  if (!fs::exists(root / "search.yaml") || !fs::exists(root / "store.sqlite")) {
    throw std::invalid_argument(fmt::format("search job folder '{}' is not inside a search folder (search.yaml and "
                                            "store.sqlite above it)", job.string()));
  }
  const YAML::Node result = LoadYamlFile((job / "result.yaml").string(), "search result");
  const YAML::Node search = LoadYamlFile((root / "search.yaml").string(), "search folder record");
  const std::string task = result["task"].as<std::string>(""), variant = result["search"].as<std::string>("");
  const uint64_t seed = result["seed"].as<uint64_t>(0);
  const std::string selected = result["selected_space"].as<std::string>("");
  if (selected.empty()) {
    throw std::invalid_argument(fmt::format("search job '{}' has not finished: its result.yaml names no selected "
                                            "space yet (rerun the search to finish it)", job.string()));
  }
  const std::string want = ParseSpaceSpec(selected).ToString();
  const std::string experiment = search["name"].as<std::string>("") + "." + variant;
  const std::unique_ptr<ResultStore> store =
      ResultStore::Open((root / "store.sqlite").string(), ResultStore::Mode::kExisting);
  std::string best;
  int64_t best_steps = -1;
  for (const TrialRow& row : store->Trials(experiment)) {
    if (row.spec.task != task || row.spec.seed != seed || row.status != TrialStatus::kDone) continue;
    TrainConfig cfg;
    try {
      cfg = FromYaml(row.spec.config_yaml);
    } catch (const std::exception&) {
      continue;
    }
    if (cfg.space.ToString() != want || cfg.sac.dropout != 0.0) continue;
    const fs::path dir = TrialDir(root.string(), row.spec.id);
    if (HasPolicyFile(dir) && row.spec.steps > best_steps) {
      best = dir.string();
      best_steps = row.spec.steps;
    }
  }
  if (best.empty()) {
    const int64_t k = result["K"].as<int64_t>(0);
    const std::string preset = search["sac_preset"].as<std::string>("");
    throw std::invalid_argument(fmt::format(
        "search job '{}': its selected space was not trained as such (Algorithm 2 pruned it after its last "
        "training, or the trial folders were removed); train it and deploy that run: obspace train --task {} "
        "--space '{}' --steps {} --seed {}{} --run runs/selected && obspace deploy runs/selected",
        job.string(), task, selected, k > 0 ? k : 100000, seed, preset.empty() ? "" : " --sac " + preset));
  }
  return best;
}

// Which folder holds the policy file that `dir` names.
std::string ResolvePolicyFolder(const std::string& dir) {
  const fs::path p(dir);
  if (!fs::exists(p)) {
    throw std::invalid_argument(fmt::format("'{}' does not exist (give a run folder of obspace train, a trial "
                                            "folder, or a search folder)", dir));
  }
  if (!fs::is_directory(p)) {
    throw std::invalid_argument(fmt::format("'{}' is a file, not a folder (give the run, trial or search folder "
                                            "that holds the policy)", dir));
  }
  if (HasPolicyFile(p)) return dir;
  if (fs::exists(p / "result.yaml")) return SelectedPolicyFolder(p);
  if (fs::exists(p / "search.yaml")) {
    const std::vector<fs::path> jobs = SearchJobs(p);
    if (jobs.size() == 1) return SelectedPolicyFolder(jobs[0]);
    if (jobs.empty()) throw std::invalid_argument(fmt::format("search folder '{}' has no finished search job yet", dir));
    std::string list;
    for (const fs::path& j : jobs) list += (list.empty() ? "" : ", ") + j.string();
    throw std::invalid_argument(fmt::format("search folder '{}' has {} search jobs; name one: {}", dir, jobs.size(), list));
  }
  if (fs::exists(p / "experiment.yaml") || fs::exists(p / "store.sqlite")) {
    throw std::invalid_argument(fmt::format("'{}' is an experiment folder; deploy one of its trials: {}/trials/<id> "
                                            "(csv/trials.csv lists them)", dir, dir));
  }
  if (fs::exists(p / "scores.yaml") || fs::exists(p / "config.yaml")) {
    throw std::invalid_argument(fmt::format("run folder '{}' has no policy.ckpt or checkpoint.ckpt (its training "
                                            "did not save a policy)", dir));
  }
  throw std::invalid_argument(fmt::format("'{}' is not a folder obspace wrote: it has no policy.ckpt or "
                                          "checkpoint.ckpt, result.yaml or search.yaml", dir));
}

// Splits the actor's flat parameters (LibTorch's order, rl/sac_state.h).
ActorNetwork SplitActor(const std::vector<float>& flat, int obs_dim, int act_dim, const std::vector<int>& hidden,
                        const std::string& path) {
  ActorNetwork net;
  size_t at = 0;
  auto take = [&](int in, int out) {
    DenseLayer l;
    l.in = in;
    l.out = out;
    const size_t nw = static_cast<size_t>(in) * out;
    if (at + nw + out > flat.size()) {
      throw std::invalid_argument(fmt::format("'{}': the actor's {} parameters do not fit the network of its config "
                                              "({} inputs, hidden {}, {} actions)", path, flat.size(), obs_dim,
                                              fmt::join(hidden, "x"), act_dim));
    }
    l.weight.assign(flat.begin() + at, flat.begin() + at + nw);
    at += nw;
    l.bias.assign(flat.begin() + at, flat.begin() + at + out);
    at += out;
    return l;
  };
  int in = obs_dim;
  for (int h : hidden) {
    net.hidden.push_back(take(in, h));
    in = h;
  }
  net.mean = take(in, act_dim);
  net.log_std = take(in, act_dim);
  if (at != flat.size()) {
    throw std::invalid_argument(fmt::format("'{}': the actor has {} parameters, its config's network {}", path,
                                            flat.size(), at));
  }
  return net;
}

std::string Name(const mjModel& m, mjtObj type, int id) {
  const char* n = id >= 0 ? mj_id2name(&m, type, id) : nullptr;
  return (n && n[0]) ? std::string(n) : std::string(mju_type2Str(type)) + " " + std::to_string(id);
}

// Which part of the robot gives a channel (layout.json's "source").
std::string SourceOf(const mjModel& m, const ObsModelInfo& info, const ChannelSlice& sl) {
  if (!sl.def) return "the actions this policy sent at the previous control steps (feed back what you sent)";
  const std::string ch = sl.def->name;
  auto names = [&](mjtObj type, const std::vector<int>& ids) {
    std::vector<std::string> out;
    for (int i : ids) out.push_back(Name(m, type, i));
    return fmt::format("{}", fmt::join(out, ", "));
  };
  const std::string imu = info.imu_site >= 0 ? "an IMU at site 'imu'" : "an IMU in the frame of body '" +
                                                                             Name(m, mjOBJ_BODY, info.root_body) + "'";
  if (ch == "sensor") {
    const int s = sl.options.object;
    return fmt::format("MJCF sensor '{}' ({} on {} '{}')", Name(m, mjOBJ_SENSOR, s), SensorTypeName(m.sensor_type[s]),
                       mju_type2Str(m.sensor_objtype[s]), Name(m, static_cast<mjtObj>(m.sensor_objtype[s]),
                                                               m.sensor_objid[s]));
  }
  if (ch == "q_jt") return "joint encoders: " + names(mjOBJ_JOINT, info.joints);
  if (ch == "q_jt_dot") return "joint velocities (encoder rates) of: " + names(mjOBJ_JOINT, info.joints);
  if (ch == "theta") return "orientation from " + imu + " (roll, pitch, yaw)";
  if (ch == "theta_dot") return "gyro of " + imu;
  if (ch == "c1_ddot") return "accelerometer of " + imu;
  if (ch == "contact" || ch == "contact_count") {
    std::vector<int> sites;
    for (int s : info.touch) sites.push_back(m.sensor_objid[s]);
    return (ch == "contact" ? "contact switches (touch above the threshold) at sites: "
                            : "count since the episode began of contact flags at sites: ") + names(mjOBJ_SITE, sites);
  }
  if (ch == "prev_action") return "the action this policy sent at the previous control step (feed back what you sent)";
  if (ch == "t") return "your control loop's clock: seconds since the episode began";
  if (ch == "frame") return "your control loop's counter: control steps since the episode began";
  if (ch == "noise") return "random numbers you draw, uniform in [-1, 1] (a probe channel: it carries nothing)";
  if (ch == "oai") return "Gymnasium's default observation of the task: simulation state, needs a state estimate";
  return std::string("a state estimate (motion capture or an estimator): ") + sl.def->description;
}

}  // namespace

DeployedPolicy DeployedPolicy::Load(const std::string& dir) {
  const std::string folder = ResolvePolicyFolder(dir);
  DeployedPolicy p = LoadFile(PolicyFileOf(folder));
  p.origin_ = folder;
  return p;
}

DeployedPolicy DeployedPolicy::LoadFile(const std::string& path) {
  DeployedPolicy p;
  p.origin_ = path;
  TensorArchive ar;
  std::vector<float> actor;
  try {
    ar = TensorArchive::ReadFile(path);
    p.config_ = FromYaml(ar.Text("config"));
    actor = ar.F32("backend/actor");
  } catch (const ArchiveError& e) {
    throw std::invalid_argument(std::string(e.what()) + "; not a readable obspace policy");
  }
  for (const char* key : {"provenance_record", "provenance_history", "provenance"}) {
    if (ar.Has(key)) {
      p.provenance_ = ar.Text(key);
      break;
    }
  }
  const TrainConfig& cfg = p.config_;
  if (cfg.mask.Active()) {
    throw std::invalid_argument(fmt::format(
        "'{}' was trained with mask groups ({}: a masked search's selector run), so its policy reads {} visibility "
        "inputs after the space's; deploy a run of the selected space (obspace train --space ...)",
        path, GroupMaskText(cfg.mask), cfg.mask.groups.size()));
  }
  p.task_ = TaskModel::Load(cfg.task);
  p.space_ = ObservationSpace::Build(*p.task_, cfg.space.Canonical());
  p.obs_dim_ = p.space_->dim();
  p.act_dim_ = p.task_->action_dim();
  p.net_ = SplitActor(actor, p.obs_dim_, p.act_dim_, cfg.sac.hidden, path);
  p.net_.log_std_min = cfg.sac.log_std_min;
  p.net_.log_std_max = cfg.sac.log_std_max;
  const mjModel& m = p.task_->model();
  for (int a = 0; a < m.nu; ++a) {
    const double lo = m.actuator_ctrlrange[2 * a], hi = m.actuator_ctrlrange[2 * a + 1];
    p.mid_.push_back(static_cast<float>(0.5 * (lo + hi)));
    p.half_.push_back(static_cast<float>(0.5 * (hi - lo)));
  }
  // Clip and scale of each dimension: a channel's options, on every lag of it.
  const float inf = std::numeric_limits<float>::infinity();
  p.clip_lo_.assign(static_cast<size_t>(p.obs_dim_), -inf);
  p.clip_hi_.assign(static_cast<size_t>(p.obs_dim_), inf);
  p.scale_.assign(static_cast<size_t>(p.obs_dim_), 1.0f);
  const ObsModelInfo& info = p.space_->info();
  for (const ChannelSlice& sl : p.space_->layout()) {
    const Corruption& k = sl.options.corruption;
    for (int i = 0; i < sl.size; ++i) {
      const size_t d = static_cast<size_t>(sl.offset + i);
      if (k.clip > 0) {
        p.clip_lo_[d] = static_cast<float>(-k.clip);
        p.clip_hi_[d] = static_cast<float>(k.clip);
      }
      p.scale_[d] = static_cast<float>(k.scale);
    }
    if (k.clip > 0 || k.scale != 1.0) p.has_pre_ = true;
    LayoutEntry e;
    e.channel = sl.channel;
    e.lag = sl.lag;
    e.offset = sl.offset;
    e.size = sl.size;
    e.labels = sl.labels;
    e.units = DimensionUnits(m, info, sl);
    e.description = sl.def ? sl.def->description : "the previous actions (history)";
    e.hardware = sl.def ? sl.def->hardware : true;
    e.source = SourceOf(m, info, sl);
    e.lo = sl.def ? sl.def->lo : -1.0;
    e.hi = sl.def ? sl.def->hi : 1.0;
    if (!sl.def) {  // the action history is in the actuators' units
      e.lo = *std::min_element(m.actuator_ctrlrange, m.actuator_ctrlrange + 2 * m.nu);
      e.hi = *std::max_element(m.actuator_ctrlrange, m.actuator_ctrlrange + 2 * m.nu);
    }
    e.corruption = k;
    p.layout_.push_back(std::move(e));
  }
  return p;
}

std::vector<std::string> DeployedPolicy::action_names() const {
  std::vector<std::string> out;
  const mjModel& m = task_->model();
  for (int a = 0; a < m.nu; ++a) out.push_back(Name(m, mjOBJ_ACTUATOR, a));
  return out;
}

void DeployedPolicy::Preprocess(std::span<const float> sensors, std::span<float> obs) const {
  for (int i = 0; i < obs_dim_; ++i) {
    obs[i] = std::min(std::max(sensors[i], clip_lo_[i]), clip_hi_[i]) * scale_[i];
  }
}

void DeployedPolicy::ToSensors(std::span<const float> env_obs, std::span<float> sensors) const {
  for (int i = 0; i < obs_dim_; ++i) sensors[i] = scale_[i] != 0.0f ? env_obs[i] / scale_[i] : env_obs[i];
}

void DeployedPolicy::Act(std::span<const float> sensors, std::span<float> action) const {
  std::vector<float> obs(static_cast<size_t>(obs_dim_));
  Preprocess(sensors, obs);
  Predict(obs, action);
}

void DeployedPolicy::Predict(std::span<const float> env_obs, std::span<float> action, bool deterministic,
                             Rng* rng) const {
  if (static_cast<int>(env_obs.size()) != obs_dim_ || static_cast<int>(action.size()) != act_dim_) {
    throw std::invalid_argument(fmt::format("observation of {} values and action of {} for a policy of {} inputs and "
                                            "{} actions", env_obs.size(), action.size(), obs_dim_, act_dim_));
  }
  if (!deterministic && !rng) throw std::invalid_argument("a stochastic action needs a random stream");
  std::vector<float> x(env_obs.begin(), env_obs.end()), y;
  auto dense = [](const DenseLayer& l, const std::vector<float>& in, std::vector<float>& out) {
    out.assign(l.bias.begin(), l.bias.end());
    for (int o = 0; o < l.out; ++o) {
      const float* w = l.weight.data() + static_cast<size_t>(o) * l.in;
      float s = 0.0f;
      for (int i = 0; i < l.in; ++i) s += w[i] * in[static_cast<size_t>(i)];
      out[static_cast<size_t>(o)] += s;
    }
  };
  for (const DenseLayer& l : net_.hidden) {
    dense(l, x, y);
    for (float& v : y) v = v > 0.0f ? v : 0.0f;
    x.swap(y);
  }
  std::vector<float> mu, ls;
  dense(net_.mean, x, mu);
  if (!deterministic) dense(net_.log_std, x, ls);
  for (int a = 0; a < act_dim_; ++a) {
    double u = mu[static_cast<size_t>(a)];
    if (!deterministic) {
      const double l = std::clamp<double>(ls[static_cast<size_t>(a)], net_.log_std_min, net_.log_std_max);
      u += std::exp(l) * rng->Normal();
    }
    action[a] = static_cast<float>(mid_[static_cast<size_t>(a)] + half_[static_cast<size_t>(a)] * std::tanh(u));
  }
}

}  // namespace obspace
