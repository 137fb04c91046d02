#include "obspace/tasks/task_file.h"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>

#include "obspace/config/values.h"
#include "obspace/models/embedded.h"
#include "obspace/util/files.h"
#include "obspace/util/numbers.h"
#include "obspace/util/yaml.h"

namespace obspace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Where a bad value sits: the file and the key path ("reward[2].body").
struct Where {
  std::string file;
  [[noreturn]] void Fail(const std::string& key, const std::string& msg) const {
    throw std::invalid_argument("task file '" + file + "': " + key + ": " + msg);
  }
};

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string NamesOf(const mjModel& m, mjtObj type, int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) {
    const char* s = mj_id2name(&m, type, i);
    if (s && *s) out.push_back(s);
  }
  return out.empty() ? "(none named)" : Join(out);
}

int CountOf(const mjModel& m, mjtObj type) {
  switch (type) {
    case mjOBJ_BODY: return m.nbody;
    case mjOBJ_JOINT: return m.njnt;
    case mjOBJ_SITE: return m.nsite;
    case mjOBJ_SENSOR: return m.nsensor;
    default: return 0;
  }
}

int ResolveName(const Where& w, const std::string& key, const mjModel& m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(&m, type, name.c_str());
  if (id < 0) {
    w.Fail(key, fmt::format("no {} '{}' in the model; its {}s: {}", mju_type2Str(type), name, mju_type2Str(type),
                            NamesOf(m, type, CountOf(m, type))));
  }
  return id;
}

std::string ObjName(const mjModel& m, mjtObj type, int id) {
  const char* s = mj_id2name(&m, type, id);
  return s && *s ? s : std::to_string(id);
}

// Suffixes of the qpos / dof entries of a multi-entry joint.
const char* const kFreeQpos[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
const char* const kBallQpos[] = {"qw", "qx", "qy", "qz"};
const char* const kFreeDof[] = {"x", "y", "z", "rx", "ry", "rz"};
const char* const kBallDof[] = {"rx", "ry", "rz"};
const char* const kAxes[] = {"x", "y", "z"};

int QposSize(int type) { return type == mjJNT_FREE ? 7 : type == mjJNT_BALL ? 4 : 1; }
int DofSize(int type) { return type == mjJNT_FREE ? 6 : type == mjJNT_BALL ? 3 : 1; }

// "rootz" for a hinge/slide entry, "root:qw" inside a free or ball joint.
std::string QposName(const mjModel& m, int i) {
  for (int j = 0; j < m.njnt; ++j) {
    const int adr = m.jnt_qposadr[j], n = QposSize(m.jnt_type[j]);
    if (i < adr || i >= adr + n) continue;
    const std::string name = ObjName(m, mjOBJ_JOINT, j);
    if (n == 1) return name;
    return name + ":" + (m.jnt_type[j] == mjJNT_FREE ? kFreeQpos : kBallQpos)[i - adr];
  }
  return std::to_string(i);
}

std::string DofName(const mjModel& m, int v) {
  const int j = m.dof_jntid[v];
  const int k = v - m.jnt_dofadr[j];
  const std::string name = ObjName(m, mjOBJ_JOINT, j);
  if (DofSize(m.jnt_type[j]) == 1) return name;
  return name + ":" + (m.jnt_type[j] == mjJNT_FREE ? kFreeDof : kBallDof)[k];
}

// ---------------------------------------------------------------------------
// Entries: a resolved selection of mjData numbers (qpos[2:], a sensor, a
// body's z, ...), read without lookup during a step.
enum class Source { kQpos, kQvel, kQfrcConstraint, kCfrcExt, kSensor, kXpos, kSiteXpos, kTilt };

struct Entries {
  Source source = Source::kQpos;
  std::vector<int> index;           // into the mjData array (tilt: body ids)
  std::vector<std::string> labels;  // one per entry, e.g. "qpos[rootz]"

  double Read(const mjData& d, size_t k) const {
    const int i = index[k];
    switch (source) {
      case Source::kQpos: return d.qpos[i];
      case Source::kQvel: return d.qvel[i];
      case Source::kQfrcConstraint: return d.qfrc_constraint[i];
      case Source::kCfrcExt: return d.cfrc_ext[i];
      case Source::kSensor: return d.sensordata[i];
      case Source::kXpos: return d.xpos[i];
      case Source::kSiteXpos: return d.site_xpos[i];
      case Source::kTilt: {
        // Angle between the body's z axis and the world's z (radians).
        const double zz = std::clamp(static_cast<double>(d.xmat[9 * i + 8]), -1.0, 1.0);
        return std::acos(zz);
      }
    }
    return 0.0;
  }
  size_t size() const { return index.size(); }
};

// Index selection over n entries: an integer (negative counts from the end),
// a slice "a:b" / "a:" / ":b" / ":", a joint (or body) name, or a list of these.
void SelectIndices(const Where& w, const std::string& key, const YAML::Node& node, int n,
                   const std::function<std::pair<int, int>(const std::string&)>& by_name, std::vector<int>& out) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) SelectIndices(w, key + "[" + std::to_string(i) + "]", node[i], n, by_name, out);
    return;
  }
  if (!node.IsScalar()) w.Fail(key, "must be an index, a slice 'a:b', a name or a list of these");
  const std::string text = node.Scalar();
  auto parse_int = [&](const std::string& s, int dflt) -> int {
    if (s.empty()) return dflt;
    const std::optional<int64_t> v = ReadInteger(s);
    if (!v || *v < INT_MIN || *v > INT_MAX) w.Fail(key, "'" + text + "' is not an index, a slice 'a:b' or a name");
    return static_cast<int>(*v < 0 ? *v + n : *v);
  };
  const size_t colon = text.find(':');
  const bool numeric = !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-' || text[0] == ':');
  if (colon != std::string::npos && numeric) {
    const int a = std::max(0, parse_int(text.substr(0, colon), 0));
    const int b = std::min(n, parse_int(text.substr(colon + 1), n));
    if (a >= b) w.Fail(key, fmt::format("slice '{}' selects nothing of {} entries", text, n));
    for (int i = a; i < b; ++i) out.push_back(i);
  } else if (numeric) {
    const int i = parse_int(text, 0);
    if (i < 0 || i >= n) w.Fail(key, fmt::format("index {} is outside [0, {})", text, n));
    out.push_back(i);
  } else {
    const auto [start, count] = by_name(text);
    for (int i = start; i < start + count; ++i) out.push_back(i);
  }
}

// The keys a selection may use, for errors.
constexpr const char* kSelectorKeys = "qpos, qvel, qfrc_constraint, cfrc_ext, sensor, body (with axis), site (with axis), tilt";

// Parses one selection from a map holding one of kSelectorKeys.
Entries ParseEntries(const Where& w, const std::string& key, const YAML::Node& node, const mjModel& m) {
  Entries e;
  int given = 0;
  for (const char* k : {"qpos", "qvel", "qfrc_constraint", "cfrc_ext", "sensor", "body", "site", "tilt"}) given += node[k] ? 1 : 0;
  if (given > 1) w.Fail(key, std::string("names more than one quantity; give one of ") + kSelectorKeys);
  auto joint_range = [&](bool dofs) {
    return [&, dofs](const std::string& name) -> std::pair<int, int> {
      const int j = ResolveName(w, key, m, mjOBJ_JOINT, name);
      return dofs ? std::pair{m.jnt_dofadr[j], DofSize(m.jnt_type[j])}
                  : std::pair{m.jnt_qposadr[j], QposSize(m.jnt_type[j])};
    };
  };
  auto axis_of = [&](const std::string& k) -> int {
    if (!node["axis"]) w.Fail(key + ".axis", std::string("missing: a ") + k + " position needs axis: x, y or z");
    const std::string a = node["axis"].as<std::string>();
    for (int i = 0; i < 3; ++i)
      if (a == kAxes[i]) return i;
    w.Fail(key + ".axis", "'" + a + "' is not an axis; valid: x, y, z");
  };
  std::vector<int> idx;
  if (node["qpos"]) {
    e.source = Source::kQpos;
    SelectIndices(w, key + ".qpos", node["qpos"], m.nq, joint_range(false), idx);
    for (int i : idx) e.labels.push_back("qpos[" + QposName(m, i) + "]");
  } else if (node["qvel"] || node["qfrc_constraint"]) {
    const bool qvel = static_cast<bool>(node["qvel"]);
    const char* what = qvel ? "qvel" : "qfrc_constraint";
    e.source = qvel ? Source::kQvel : Source::kQfrcConstraint;
    SelectIndices(w, key + "." + what, node[what], m.nv, joint_range(true), idx);
    for (int i : idx) e.labels.push_back(std::string(what) + "[" + DofName(m, i) + "]");
  } else if (node["cfrc_ext"]) {
    // Bodies (by index, slice or name), six numbers each (torque, force).
    e.source = Source::kCfrcExt;
    std::vector<int> bodies;
    SelectIndices(w, key + ".cfrc_ext", node["cfrc_ext"], m.nbody,
                  [&](const std::string& name) { return std::pair{ResolveName(w, key + ".cfrc_ext", m, mjOBJ_BODY, name), 1}; },
                  bodies);
    for (int b : bodies)
      for (int k = 0; k < 6; ++k) {
        idx.push_back(6 * b + k);
        e.labels.push_back(fmt::format("cfrc_ext[{}][{}]", ObjName(m, mjOBJ_BODY, b), k));
      }
  } else if (node["sensor"]) {
    e.source = Source::kSensor;
    const std::string name = node["sensor"].as<std::string>();
    const int s = ResolveName(w, key + ".sensor", m, mjOBJ_SENSOR, name);
    for (int k = 0; k < m.sensor_dim[s]; ++k) {
      idx.push_back(m.sensor_adr[s] + k);
      e.labels.push_back(m.sensor_dim[s] == 1 ? "sensor:" + name : fmt::format("sensor:{}[{}]", name, k));
    }
  } else if (node["body"] || node["site"]) {
    const bool body = static_cast<bool>(node["body"]);
    const char* what = body ? "body" : "site";
    const std::string name = node[what].as<std::string>();
    const int id = ResolveName(w, key + "." + what, m, body ? mjOBJ_BODY : mjOBJ_SITE, name);
    const int a = axis_of(what);
    e.source = body ? Source::kXpos : Source::kSiteXpos;
    idx.push_back(3 * id + a);
    e.labels.push_back(fmt::format("{}[{}].{}", body ? "xpos" : "site_xpos", name, kAxes[a]));
  } else if (node["tilt"]) {
    const std::string name = node["tilt"].as<std::string>();
    e.source = Source::kTilt;
    idx.push_back(ResolveName(w, key + ".tilt", m, mjOBJ_BODY, name));
    e.labels.push_back("tilt[" + name + "]");
  } else {
    w.Fail(key, std::string("names no quantity; give one of ") + kSelectorKeys);
  }
  e.index = std::move(idx);
  return e;
}

// Refuses keys outside `valid` in a map.
void CheckKeys(const Where& w, const std::string& key, const YAML::Node& node, const std::vector<std::string>& valid) {
  if (!node.IsMap()) w.Fail(key, "must be a map");
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(valid.begin(), valid.end(), k) == valid.end()) {
      w.Fail(key.empty() ? k : key + "." + k, "unknown key; valid keys: " + Join(valid));
    }
  }
}

std::vector<std::string> WithSelectorKeys(std::vector<std::string> keys) {
  for (const char* k : {"qpos", "qvel", "qfrc_constraint", "cfrc_ext", "sensor", "body", "site", "axis", "tilt"}) keys.push_back(k);
  return keys;
}

double Number(const Where& w, const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) w.Fail(key, "must be a number");
  const std::string t = n.Scalar();
  if (t == ".inf" || t == "inf") return kInf;
  if (t == "-.inf" || t == "-inf") return -kInf;
  const std::optional<double> x = ReadNumber(t, /*allow_inf=*/true);
  if (!x) w.Fail(key, "'" + t + "' is not a number");
  return *x;
}

// true or false (yes/no, on/off, y/n too), as every setting's bool reads.
bool Flag(const Where& w, const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) w.Fail(key, "must be true or false");
  try {
    return config::Bool(key.c_str(), n.Scalar());
  } catch (const std::invalid_argument&) {
    w.Fail(key, "'" + n.Scalar() + "' must be true or false");
  }
}

// A number that must be finite and within [lo, hi] (weights, coefficients,
// targets, noise scales): the range is in the error.
double Bounded(const Where& w, const std::string& key, const YAML::Node& n, double lo, double hi) {
  const double x = Number(w, key, n);
  if (!(x >= lo && x <= hi)) w.Fail(key, fmt::format("{} is outside [{:g}, {:g}]", n.Scalar(), lo, hi));
  return x;
}
// How large a reward weight, coefficient or target may be: far beyond any
// reward's scale, and still finite in every sum of a 1000-step episode.
constexpr double kMaxCoefficient = 1e6;
// Frame skip and episode length: MuJoCo steps per env step, env steps per episode.
constexpr int kMaxFrameSkip = 1000;
constexpr int kMaxEpisodeSteps = 10'000'000;


// ---------------------------------------------------------------------------
// The rules.

// A healthy condition: every selected entry in the range (open or closed
// bounds), or finite.
struct Condition {
  Entries entries;
  double lo = -kInf, hi = kInf;
  bool closed = false;  // [lo, hi] (Gym's Ant) instead of (lo, hi) (Gym's Hopper, Walker2d)
  bool finite = false;  // holds iff every entry is finite

  bool Holds(const mjData& d) const {
    for (size_t k = 0; k < entries.size(); ++k) {
      const double v = entries.Read(d, k);
      if (finite) {
        if (!std::isfinite(v)) return false;
      } else if (closed ? !(lo <= v && v <= hi) : !(lo < v && v < hi)) {
        return false;
      }
    }
    return true;
  }
};

enum class TermKind { kForwardVelocity, kHealthy, kAlive, kUpright, kCtrlCost, kContactCost, kDistanceCost, kStateCost };

struct TermInfo {
  const char* name;
  TermKind kind;
  const char* formula;  // for docs and errors
};

const TermInfo kTermKinds[] = {
    {"forward_velocity", TermKind::kForwardVelocity, "+ w * (f_after - f_before) / dt, f = the task's `forward` coordinate"},
    {"healthy", TermKind::kHealthy, "+ w when healthy (or always with terminate_when_unhealthy: Gym's -v4 rule)"},
    {"alive", TermKind::kAlive, "+ w on every step"},
    {"upright", TermKind::kUpright, "+ w * R_zz of `body` (cos of its tilt from vertical)"},
    {"ctrl_cost", TermKind::kCtrlCost, "- w * sum_i a_i^2 (the action as given, unclipped)"},
    {"contact_cost", TermKind::kContactCost, "- w * sum clip(cfrc_ext, lo, hi)^2 over every body (Gym's Ant)"},
    {"distance_cost", TermKind::kDistanceCost, "- w * sum_a k_a * (p_a - target_a)^2, p = `site` or `body` position"},
    {"state_cost", TermKind::kStateCost, "- w * sum_i k_i * s_i^2 over selected entries s (qpos, qvel, sensor, ...)"},
};

struct Term {
  TermKind kind;
  std::string name;  // the info name (StepInfo::reward_terms)
  double weight = 1.0;
  int body = -1;
  Entries entries;           // distance: the 3 position entries; state: the selection
  std::vector<double> coef;  // per entry
  std::vector<double> target;
  double clip_lo = -1.0, clip_hi = 1.0;
};

struct ObsPart {
  Entries entries;
  enum class Fn { kNone, kSin, kCos } fn = Fn::kNone;
  double clip = 0.0;  // > 0: clip to [-clip, clip]
};

class FileTask final : public Task {
 public:
  // Facts and rules parsed by LoadTaskFile.
  std::vector<Term> terms;
  std::vector<Condition> healthy;
  bool terminate_when_unhealthy = true;
  Entries forward;  // one entry; empty: qpos[0]
  int keyframe = -1;
  enum class Noise { kNone, kUniform, kNormal };
  Noise qpos_noise = Noise::kNone, qvel_noise = Noise::kNone;
  double qpos_scale = 0.0, qvel_scale = 0.0;
  std::vector<ObsPart> observation;
  int obs_dim = 0;
  bool needs_rne = false;
  std::vector<NamedChannels> presets, groups;

  void ApplyResetNoise(const mjModel& m, mjData& d, Rng& rng) const override {
    if (keyframe >= 0) mj_resetDataKeyframe(&m, &d, keyframe);
    // qpos draws first, then qvel (Gym's reset_model).
    for (int i = 0; i < m.nq && qpos_noise != Noise::kNone; ++i) d.qpos[i] += Draw(rng, qpos_noise, qpos_scale);
    for (int i = 0; i < m.nv && qvel_noise != Noise::kNone; ++i) d.qvel[i] += Draw(rng, qvel_noise, qvel_scale);
  }

  double ForwardPosition(const mjModel&, const mjData& d) const override {
    return forward.size() ? forward.Read(d, 0) : d.qpos[0];
  }

  bool NeedsRnePostConstraint() const override { return needs_rne; }
  bool ForwardPositionIsState() const override { return forward.size() == 0 || forward.source == Source::kQpos; }

  bool IsHealthy(const mjData& d) const {
    for (const Condition& c : healthy)
      if (!c.Holds(d)) return false;
    return true;
  }

  StepOutcome Evaluate(const mjModel& m, const mjData& d, const StepContext& ctx, StepInfo& info) const override {
    const bool ok = IsHealthy(d);
    // Terms are summed in file order from 0 (the built-in tasks' order gives
    // the same double, tests/tasks/task_file_test.cc).
    double reward = 0.0;
    for (const Term& t : terms) {
      const double v = Value(t, m, d, ctx, info, ok);
      reward += v;
      info.AddTerm(t.name.c_str(), v);
    }
    StepOutcome out;
    out.reward = reward;
    out.terminated = terminate_when_unhealthy && !ok;
    return out;
  }

  int DefaultObservationDim(const mjModel&) const override { return obs_dim; }

  void DefaultObservation(const mjModel&, const mjData& d, float* out) const override {
    for (const ObsPart& p : observation) {
      for (size_t k = 0; k < p.entries.size(); ++k) {
        double v = p.entries.Read(d, k);
        if (p.fn == ObsPart::Fn::kSin) v = std::sin(v);
        if (p.fn == ObsPart::Fn::kCos) v = std::cos(v);
        if (p.clip > 0.0) v = v < -p.clip ? -p.clip : (v > p.clip ? p.clip : v);
        *out++ = static_cast<float>(v);
      }
    }
  }

  std::vector<std::string> DefaultObservationLabels(const mjModel&) const override {
    std::vector<std::string> out;
    for (const ObsPart& p : observation)
      for (const std::string& l : p.entries.labels) {
        if (p.fn == ObsPart::Fn::kNone) {
          out.push_back(l);
        } else {
          out.push_back(std::string(p.fn == ObsPart::Fn::kSin ? "sin(" : "cos(") + l + ")");
        }
      }
    return out;
  }

  const std::vector<NamedChannels>& TaskPresets() const override { return presets; }
  const std::vector<NamedChannels>& SearchGroups() const override { return groups; }

 private:
  static double Draw(Rng& rng, Noise n, double scale) {
    return n == Noise::kUniform ? rng.Uniform(-scale, scale) : scale * rng.Normal();
  }

  double Value(const Term& t, const mjModel& m, const mjData& d, const StepContext& ctx, const StepInfo& info,
               bool ok) const {
    switch (t.kind) {
      case TermKind::kForwardVelocity: return t.weight * info.x_velocity;
      case TermKind::kHealthy: return (ok || terminate_when_unhealthy) ? t.weight : 0.0;
      case TermKind::kAlive: return t.weight;
      case TermKind::kUpright: return t.weight * d.xmat[9 * t.body + 8];
      case TermKind::kCtrlCost: return -(t.weight * SquaredNorm(ctx.action));
      case TermKind::kContactCost: {
        double s = 0.0;
        for (int i = 0; i < 6 * m.nbody; ++i) {
          const double f = std::clamp(static_cast<double>(d.cfrc_ext[i]), t.clip_lo, t.clip_hi);
          s += f * f;
        }
        return -(t.weight * s);
      }
      case TermKind::kDistanceCost:
      case TermKind::kStateCost: {
        // (k * e) * e, the order of the built-in tasks' penalties.
        double s = 0.0;
        for (size_t k = 0; k < t.entries.size(); ++k) {
          if (t.coef[k] == 0.0) continue;
          const double e = t.entries.Read(d, k) - t.target[k];
          s += t.coef[k] * e * e;
        }
        return -(t.weight * s);
      }
    }
    return 0.0;
  }
};

const TermInfo* FindTermKind(const std::string& name) {
  for (const TermInfo& t : kTermKinds)
    if (name == t.name) return &t;
  return nullptr;
}

// Per-entry coefficients: a number for all, a list (one per entry), or for
// distance a map {x: k, y: k, z: k}.
std::vector<double> Coefficients(const Where& w, const std::string& key, const YAML::Node& n, size_t count, double dflt,
                                 bool axes) {
  std::vector<double> out(count, dflt);
  if (!n) return out;
  if (n.IsScalar()) {
    std::fill(out.begin(), out.end(), Bounded(w, key, n, -kMaxCoefficient, kMaxCoefficient));
  } else if (n.IsSequence()) {
    if (n.size() != count) w.Fail(key, fmt::format("has {} entries, the selection has {}", n.size(), count));
    for (size_t i = 0; i < count; ++i) out[i] = Bounded(w, key + "[" + std::to_string(i) + "]", n[i], -kMaxCoefficient, kMaxCoefficient);
  } else if (axes && n.IsMap()) {
    std::fill(out.begin(), out.end(), 0.0);
    for (const auto& kv : n) {
      const std::string a = kv.first.as<std::string>();
      const int i = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
      if (i < 0) w.Fail(key + "." + a, "not an axis; valid: x, y, z");
      out[i] = Bounded(w, key + "." + a, kv.second, -kMaxCoefficient, kMaxCoefficient);
    }
  } else {
    w.Fail(key, "must be a number or a list of numbers");
  }
  return out;
}

Term ParseTerm(const Where& w, const std::string& key, const YAML::Node& n, const mjModel& m) {
  if (!n.IsMap() || !n["term"]) w.Fail(key, "a reward entry is a map with `term` (one of " + TaskFileTermList() + ")");
  const std::string kind = n["term"].as<std::string>();
  const TermInfo* info = FindTermKind(kind);
  if (!info) w.Fail(key + ".term", "unknown term '" + kind + "'; valid terms: " + TaskFileTermList());
  Term t;
  t.kind = info->kind;
  t.name = n["name"] ? n["name"].as<std::string>() : kind;
  if (n["weight"]) t.weight = Bounded(w, key + ".weight", n["weight"], -kMaxCoefficient, kMaxCoefficient);
  switch (t.kind) {
    case TermKind::kForwardVelocity:
    case TermKind::kHealthy:
    case TermKind::kAlive:
    case TermKind::kCtrlCost:
      CheckKeys(w, key, n, {"term", "name", "weight"});
      break;
    case TermKind::kUpright:
      CheckKeys(w, key, n, {"term", "name", "weight", "body"});
      if (!n["body"]) w.Fail(key + ".body", "missing: upright needs the body whose z axis should point up");
      t.body = ResolveName(w, key + ".body", m, mjOBJ_BODY, n["body"].as<std::string>());
      break;
    case TermKind::kContactCost: {
      CheckKeys(w, key, n, {"term", "name", "weight", "range"});
      if (n["range"]) {
        if (!n["range"].IsSequence() || n["range"].size() != 2) w.Fail(key + ".range", "must be [lo, hi]");
        t.clip_lo = Number(w, key + ".range[0]", n["range"][0]);
        t.clip_hi = Number(w, key + ".range[1]", n["range"][1]);
        if (!(t.clip_lo < t.clip_hi)) w.Fail(key + ".range", "lo must be below hi");
      }
      break;
    }
    case TermKind::kDistanceCost: {
      CheckKeys(w, key, n, {"term", "name", "weight", "body", "site", "target", "axes"});
      if (!n["body"] == !n["site"]) w.Fail(key, "distance_cost needs exactly one of body, site");
      const bool body = static_cast<bool>(n["body"]);
      const char* what = body ? "body" : "site";
      const std::string name = n[what].as<std::string>();
      const int id = ResolveName(w, key + "." + what, m, body ? mjOBJ_BODY : mjOBJ_SITE, name);
      t.entries.source = body ? Source::kXpos : Source::kSiteXpos;
      for (int a = 0; a < 3; ++a) {
        t.entries.index.push_back(3 * id + a);
        t.entries.labels.push_back(name + "." + kAxes[a]);
      }
      t.coef = Coefficients(w, key + ".axes", n["axes"], 3, 1.0, /*axes=*/true);
      t.target = Coefficients(w, key + ".target", n["target"], 3, 0.0, /*axes=*/true);
      break;
    }
    case TermKind::kStateCost: {
      CheckKeys(w, key, n, WithSelectorKeys({"term", "name", "weight", "coef", "target"}));
      t.entries = ParseEntries(w, key, n, m);
      t.coef = Coefficients(w, key + ".coef", n["coef"], t.entries.size(), 1.0, false);
      t.target = Coefficients(w, key + ".target", n["target"], t.entries.size(), 0.0, false);
      break;
    }
  }
  return t;
}

Condition ParseCondition(const Where& w, const std::string& key, const YAML::Node& n, const mjModel& m) {
  CheckKeys(w, key, n, WithSelectorKeys({"range", "closed", "finite"}));
  Condition c;
  c.entries = ParseEntries(w, key, n, m);
  if (n["finite"]) {
    c.finite = Flag(w, key + ".finite", n["finite"]);
    if (!c.finite) w.Fail(key + ".finite", "only `finite: true` is meaningful");
    if (n["range"]) w.Fail(key, "give either range or finite, not both");
    return c;
  }
  if (!n["range"] || !n["range"].IsSequence() || n["range"].size() != 2) {
    w.Fail(key + ".range", "missing or not [lo, hi] (use .inf for no bound)");
  }
  c.lo = Number(w, key + ".range[0]", n["range"][0]);
  c.hi = Number(w, key + ".range[1]", n["range"][1]);
  if (!(c.lo < c.hi)) w.Fail(key + ".range", fmt::format("[{}, {}]: lo must be below hi", c.lo, c.hi));
  if (n["closed"]) c.closed = Flag(w, key + ".closed", n["closed"]);
  return c;
}

std::vector<NamedChannels> ParseNamedLists(const Where& w, const std::string& key, const YAML::Node& n,
                                           const mjModel& m) {
  std::vector<NamedChannels> out;
  if (!n) return out;
  if (!n.IsMap()) w.Fail(key, "must be a map of name: [channel, ...]");
  for (const auto& kv : n) {
    NamedChannels nc;
    nc.name = kv.first.as<std::string>();
    const std::string k = key + "." + nc.name;
    try {
      CheckFolderName("the name", nc.name);  // a preset's name is a space's text, which names run folders
    } catch (const std::invalid_argument& e) {
      w.Fail(k, e.what());
    }
    const YAML::Node& items = kv.second;
    if (!items.IsSequence() || items.size() == 0) w.Fail(k, "must be a non-empty list of channel or preset names");
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string item = items[i].as<std::string>();
      // Sensor names are checked here; other names when a space is built
      // (obs/ resolves them, with the list of valid channels).
      if (item.starts_with("sensor:")) ResolveName(w, k + "[" + std::to_string(i) + "]", m, mjOBJ_SENSOR, item.substr(7));
      nc.items.push_back(item);
    }
    out.push_back(std::move(nc));
  }
  return out;
}

// The file's text and the folder its model path is relative to.
struct TaskText {
  std::string text;
  bool builtin = false;
  std::string dir;
};

TaskText ReadSource(const std::string& path) {
  TaskText s;
  if (path.starts_with("builtin:")) {
    s.builtin = true;
    s.text = std::string(EmbeddedModel(path.substr(8)));
    if (s.text.empty()) throw std::invalid_argument("no shipped task file '" + path.substr(8) + "'");
    return s;
  }
  if (!std::filesystem::is_regular_file(path)) {
    throw std::invalid_argument("task file '" + path + "' does not exist (a task is a registered name, see `obspace tasks`, or a .yaml task file)");
  }
  s.text = ReadTextFile(path);
  s.dir = std::filesystem::path(path).parent_path().string();
  return s;
}

const std::vector<std::string> kTopKeys = {"name",    "description",   "gym_id",  "model",   "frame_skip",
                                           "max_episode_steps", "paper_hidden", "forward", "reward",  "healthy",
                                           "terminate_when_unhealthy", "reset", "observation", "presets", "groups",
                                           "requires"};

TaskSpec ParseSpec(const Where& w, const YAML::Node& root, const std::string& path) {
  CheckKeys(w, "", root, kTopKeys);
  TaskSpec spec;
  const std::string stem = std::filesystem::path(path.starts_with("builtin:") ? path.substr(8) : path).stem().string();
  spec.name = root["name"] ? root["name"].as<std::string>() : stem;
  // Run and search folders are named after the task: never a path.
  try {
    CheckFolderName("the task's name", spec.name);
  } catch (const std::invalid_argument& e) {
    w.Fail("name", e.what());
  }
  spec.gym_id = root["gym_id"] ? root["gym_id"].as<std::string>() : "";
  if (!root["model"]) w.Fail("model", "missing: the MJCF file of the robot (relative to the task file)");
  spec.model_file = root["model"].as<std::string>();
  if (root["frame_skip"]) spec.frame_skip = static_cast<int>(Bounded(w, "frame_skip", root["frame_skip"], 1, kMaxFrameSkip));
  if (root["frame_skip"] && spec.frame_skip != Number(w, "frame_skip", root["frame_skip"]))
    w.Fail("frame_skip", root["frame_skip"].Scalar() + " is not an integer in 1.." + std::to_string(kMaxFrameSkip));
  if (root["max_episode_steps"]) {
    spec.max_episode_steps = static_cast<int>(Bounded(w, "max_episode_steps", root["max_episode_steps"], 1, kMaxEpisodeSteps));
    if (spec.max_episode_steps != Number(w, "max_episode_steps", root["max_episode_steps"]))
      w.Fail("max_episode_steps", root["max_episode_steps"].Scalar() + " is not an integer in 1.." + std::to_string(kMaxEpisodeSteps));
  }
  if (root["paper_hidden"]) {
    spec.paper_hidden = root["paper_hidden"].as<std::vector<int>>();
    if (spec.paper_hidden.empty()) w.Fail("paper_hidden", "must be a non-empty list of layer widths");
    for (int h : spec.paper_hidden)
      if (h < 1) w.Fail("paper_hidden", fmt::format("width {} must be >= 1", h));
  }
  return spec;
}

FileTask::Noise ParseNoise(const Where& w, const std::string& key, const YAML::Node& n, double& scale) {
  if (!n) return FileTask::Noise::kNone;
  CheckKeys(w, key, n, {"uniform", "normal"});
  if (n.size() != 1) w.Fail(key, "give one of uniform: s (U(-s, s)) or normal: s (s * N(0, 1))");
  const bool uniform = static_cast<bool>(n["uniform"]);
  scale = Bounded(w, key + (uniform ? ".uniform" : ".normal"), uniform ? n["uniform"] : n["normal"], 0.0, 1e3);
  return uniform ? FileTask::Noise::kUniform : FileTask::Noise::kNormal;
}

// The rules of a parsed file on a compiled model (below).
std::unique_ptr<FileTask> ParseRules(const Where& w, const YAML::Node& root, const TaskSpec& spec, const mjModel& m);

}  // namespace

std::string TaskFileTermList() {
  std::vector<std::string> names;
  for (const TermInfo& t : kTermKinds) names.push_back(t.name);
  return Join(names);
}

TaskSpec ReadTaskFileSpec(const std::string& path) {
  const TaskText src = ReadSource(path);
  const Where w{path};
  const YAML::Node root = LoadYamlText(src.text, "task file '" + path + "'");
  return WithKeyPaths(root, "task file '" + path + "'", [&] { return ParseSpec(w, root, path); });
}

std::shared_ptr<const TaskModel> LoadTaskFile(const std::string& path, const std::string& model_path,
                                              std::string reference) {
  const TaskText src = ReadSource(path);
  const Where w{path};
  const std::string what = "task file '" + path + "'";
  const YAML::Node root = LoadYamlText(src.text, what);
  return WithKeyPaths(root, what, [&]() -> std::shared_ptr<const TaskModel> {
    TaskSpec spec = ParseSpec(w, root, path);

    // The model: relative to the task file's folder (shipped files: embedded).
    ModelPtr model;
    std::string source;
    if (!model_path.empty()) {
      model = LoadModelFromFile(model_path);
      source = model_path;
    } else if (src.builtin) {
      const std::string file = std::filesystem::path(spec.model_file).filename().string();
      const std::string_view xml = EmbeddedModel(file);
      if (xml.empty()) w.Fail("model", "'" + spec.model_file + "' is not a shipped model");
      model = LoadModelFromString(xml, file);
      source = "builtin:" + file;
    } else {
      const std::filesystem::path p = std::filesystem::path(src.dir) / spec.model_file;
      if (!std::filesystem::is_regular_file(p)) {
        w.Fail("model", "'" + spec.model_file + "' does not exist (looked for " + p.string() +
                            "; the path is relative to the task file's folder)");
      }
      try {
        model = LoadModelFromFile(p.string());
      } catch (const std::exception& e) {
        w.Fail("model", e.what());
      }
      source = p.string();
    }
    std::unique_ptr<FileTask> task = ParseRules(w, root, spec, *model);
    if (reference.empty()) reference = path;
    return TaskModel::FromRules(std::move(spec), std::move(model), std::move(task), source, reference);
  });
}

std::unique_ptr<Task> LoadTaskFileRules(const std::string& path, const mjModel& m) {
  const TaskText src = ReadSource(path);
  const Where w{path};
  const std::string what = "task file '" + path + "'";
  const YAML::Node root = LoadYamlText(src.text, what);
  return WithKeyPaths(root, what, [&]() -> std::unique_ptr<Task> { return ParseRules(w, root, ParseSpec(w, root, path), m); });
}

namespace {

// What a model must have for the file's rules (`requires`), checked before
// anything else reads it, so that a --model of another robot fails naming
// what it lacks.
void CheckRequires(const Where& w, const YAML::Node& r, const TaskSpec& spec, const mjModel& m) {
  if (!r) return;
  CheckKeys(w, "requires", r, {"joints_at", "joints", "sites", "actuators"});
  const std::string where = " (requires of task file '" + w.file + "')";
  const auto whole = [&](const std::string& key, const YAML::Node& n, double lo) {
    const double x = Bounded(w, key, n, lo, 1e6);
    if (x != std::floor(x)) w.Fail(key, n.Scalar() + " is not an integer");
    return static_cast<int>(x);
  };
  const auto need = [&](mjtObj type, const std::string& name) {
    const int id = mj_name2id(&m, type, name.c_str());
    if (id < 0) {
      throw std::runtime_error("task '" + spec.name + "' needs " + mju_type2Str(type) + " '" + name +
                                  "' in its model, which has none" + where + "; its " + mju_type2Str(type) +
                                  "s: " + NamesOf(m, type, CountOf(m, type)));
    }
    return id;
  };
  // In the file's order: the first thing a model lacks is the one named.
  for (const auto& entry : r) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node v = entry.second;
    if (key == "joints_at") {
      if (!v.IsMap()) w.Fail("requires.joints_at", "must map joint names to their qpos address, e.g. {rootx: 0}");
      for (const auto& kv : v) {
        const std::string name = kv.first.as<std::string>();
        const int at = whole("requires.joints_at." + name, kv.second, 0);
        const int id = need(mjOBJ_JOINT, name);
        if (m.jnt_qposadr[id] != at || m.jnt_dofadr[id] != at) {
          throw std::runtime_error(fmt::format("task '{}' needs joint '{}' at qpos[{}], found it at qpos[{}]{}",
                                                  spec.name, name, at, m.jnt_qposadr[id], where));
        }
      }
    } else if (key == "joints" || key == "sites") {
      if (!v.IsSequence()) w.Fail("requires." + key, "must be a list of names");
      for (const auto& n : v) need(key == "joints" ? mjOBJ_JOINT : mjOBJ_SITE, n.as<std::string>());
    } else {  // actuators
      const int nu = whole("requires.actuators", v, 1);
      if (m.nu != nu) {
        throw std::runtime_error(
            fmt::format("task '{}' needs {} actuators in its model, which has {}{}", spec.name, nu, m.nu, where));
      }
    }
  }
}

std::unique_ptr<FileTask> ParseRules(const Where& w, const YAML::Node& root, const TaskSpec& spec, const mjModel& m) {
  CheckRequires(w, root["requires"], spec, m);
  if (m.nu < 1) w.Fail("model", "'" + spec.model_file + "' has no actuators (a task needs at least one)");

  auto task = std::make_unique<FileTask>();
  if (root["forward"]) {
    CheckKeys(w, "forward", root["forward"], WithSelectorKeys({}));
    task->forward = ParseEntries(w, "forward", root["forward"], m);
    if (task->forward.size() != 1) w.Fail("forward", "must select one number (e.g. qpos: 0, or body: torso with axis: x)");
  }
  if (const YAML::Node r = root["reward"]) {
    if (!r.IsSequence()) w.Fail("reward", "must be a list of terms");
    if (r.size() > static_cast<size_t>(kMaxRewardTerms)) {
      w.Fail("reward", fmt::format("has {} terms; at most {}", r.size(), kMaxRewardTerms));
    }
    for (size_t i = 0; i < r.size(); ++i) {
      Term t = ParseTerm(w, fmt::format("reward[{}]", i), r[i], m);
      for (const Term& o : task->terms) {
        if (o.name == t.name) {
          w.Fail(fmt::format("reward[{}].name", i),
                 "'" + t.name + "' is the name of another term; give each term its own `name` (the step's info lists terms by name)");
        }
      }
      task->terms.push_back(std::move(t));
    }
  } else {
    w.Fail("reward", "missing: a list of terms (" + TaskFileTermList() + ")");
  }
  if (const YAML::Node h = root["healthy"]) {
    if (!h.IsSequence()) w.Fail("healthy", "must be a list of conditions");
    for (size_t i = 0; i < h.size(); ++i) task->healthy.push_back(ParseCondition(w, fmt::format("healthy[{}]", i), h[i], m));
  }
  if (root["terminate_when_unhealthy"])
    task->terminate_when_unhealthy = Flag(w, "terminate_when_unhealthy", root["terminate_when_unhealthy"]);
  if (const YAML::Node r = root["reset"]) {
    CheckKeys(w, "reset", r, {"keyframe", "qpos_noise", "qvel_noise"});
    if (r["keyframe"]) {
      const std::string k = r["keyframe"].as<std::string>();
      task->keyframe = mj_name2id(&m, mjOBJ_KEY, k.c_str());
      if (task->keyframe < 0) w.Fail("reset.keyframe", "no keyframe '" + k + "' in the model; its keyframes: " + NamesOf(m, mjOBJ_KEY, m.nkey));
    }
    task->qpos_noise = ParseNoise(w, "reset.qpos_noise", r["qpos_noise"], task->qpos_scale);
    task->qvel_noise = ParseNoise(w, "reset.qvel_noise", r["qvel_noise"], task->qvel_scale);
  }
  if (const YAML::Node o = root["observation"]) {
    if (!o.IsSequence() || o.size() == 0) w.Fail("observation", "must be a non-empty list of parts");
    for (size_t i = 0; i < o.size(); ++i) {
      const std::string key = fmt::format("observation[{}]", i);
      CheckKeys(w, key, o[i], WithSelectorKeys({"clip", "fn"}));
      ObsPart p;
      p.entries = ParseEntries(w, key, o[i], m);
      if (o[i]["clip"]) {
        p.clip = Number(w, key + ".clip", o[i]["clip"]);
        if (!(p.clip > 0)) w.Fail(key + ".clip", "must be > 0");
      }
      if (o[i]["fn"]) {
        const std::string fn = o[i]["fn"].as<std::string>();
        if (fn == "sin") {
          p.fn = ObsPart::Fn::kSin;
        } else if (fn == "cos") {
          p.fn = ObsPart::Fn::kCos;
        } else {
          w.Fail(key + ".fn", "'" + fn + "' is not a function; valid: sin, cos");
        }
      }
      task->obs_dim += static_cast<int>(p.entries.size());
      task->needs_rne = task->needs_rne || p.entries.source == Source::kCfrcExt;
      task->observation.push_back(std::move(p));
    }
  } else {
    // Gym's convention: qpos without the root's horizontal x, then qvel.
    for (const char* k : {"qpos", "qvel"}) {
      if (std::string(k) == "qpos" && m.nq < 2) continue;
      YAML::Node n;
      n[k] = std::string(k) == "qpos" ? "1:" : ":";
      ObsPart p;
      p.entries = ParseEntries(w, "observation", n, m);
      task->obs_dim += static_cast<int>(p.entries.size());
      task->observation.push_back(std::move(p));
    }
  }
  // Anything reading cfrc_ext needs mj_rnePostConstraint after the step (else
  // the value would depend on the observation space's refresh).
  for (const Term& t : task->terms) {
    task->needs_rne = task->needs_rne || t.kind == TermKind::kContactCost || t.entries.source == Source::kCfrcExt;
  }
  for (const Condition& c : task->healthy) task->needs_rne = task->needs_rne || c.entries.source == Source::kCfrcExt;
  task->needs_rne = task->needs_rne || (task->forward.size() && task->forward.source == Source::kCfrcExt);
  task->presets = ParseNamedLists(w, "presets", root["presets"], m);
  task->groups = ParseNamedLists(w, "groups", root["groups"], m);
  return task;
}

}  // namespace

}  // namespace obspace
