// layout.json, policy.h / policy.c, the deployment folder and the parity check.
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "obspace/deploy/deploy.h"
#include "obspace/env/env.h"
#include "obspace/rl/robustness.h"
#include "obspace/util/files.h"
#include "obspace/util/process.h"
#include "obspace/util/provenance.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

std::string Json(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) out += fmt::format("\\u{:04x}", static_cast<int>(c));
        else out += c;
    }
  }
  return out + "\"";
}

// A number as JSON: null for an unbounded (infinite) bound.
std::string JsonNumber(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }

std::string JsonStrings(const std::vector<std::string>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + Json(v[i]);
  return out + "]";
}

std::string CorruptionJson(const Corruption& k) {
  std::string out;
  for (const CorruptionField& f : CorruptionFields()) {
    out += fmt::format("{}{}: {}", out.empty() ? "{" : ", ", Json(f.key), JsonNumber(f.Get(k)));
  }
  return out + "}";
}

// An identifier for C: letters, digits and _ (upper case for macros).
std::string Identifier(std::string_view s, bool upper) {
  std::string out;
  for (const char c : s) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) != 0;
    out += ok ? static_cast<char>(upper ? std::toupper(static_cast<unsigned char>(c))
                                        : std::tolower(static_cast<unsigned char>(c)))
              : '_';
  }
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  return out;
}

// Floats as a C initializer: shortest text that reads back to the same float.
std::string CFloats(const std::vector<float>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i % 8 == 0) out += "\n   ";
    if (std::isinf(v[i])) out += v[i] > 0 ? " INFINITY," : " -INFINITY,";
    else {
      std::string t = fmt::format("{:.9g}", v[i]);
      if (t.find_first_of(".e") == std::string::npos) t += ".0";
      out += " " + t + "f,";
    }
  }
  return out + "\n";
}

// A comment-safe text (no "*/").
std::string CComment(std::string s) {
  for (size_t at; (at = s.find("*/")) != std::string::npos;) s.replace(at, 2, "* /");
  return s;
}

const char* kHistoryOrder =
    "[o_t | o_{t-1} | ... | o_{t-N+1} | a_{t-1} | ... | a_{t-N+1}]: the newest frame first, then the actions "
    "sent before it, newest first; at an episode's start every frame is the first one and the actions are 0";

}  // namespace

std::string LayoutJson(const DeployedPolicy& p) {
  const ObservationSpace& space = *p.space();
  const mjModel& m = p.task()->model();
  std::string j = "{\n";
  j += "  \"format\": \"obspace.layout/1\",\n";
  j += fmt::format("  \"task\": {},\n  \"task_source\": {},\n", Json(p.config().task), Json(p.task()->source()));
  j += fmt::format("  \"observation_space\": {},\n", Json(space.spec().ToString()));
  j += fmt::format("  \"obs_dim\": {},\n  \"frame_dim\": {},\n  \"history\": {},\n", p.obs_dim(), space.base_dim(),
                   space.history());
  j += fmt::format("  \"control_dt\": {},\n", JsonNumber(p.task()->dt()));
  j += fmt::format("  \"history_order\": {},\n", Json(kHistoryOrder));
  j += fmt::format("  \"input\": {},\n",
                   Json(p.has_preprocessing()
                            ? "each entry's raw value in its units; policy.onnx and policy.c clip and scale it "
                              "(the entry's preprocessing) as training did"
                            : "each entry's value in its units, exactly as the simulation gave it in training"));
  j += "  \"observation\": [\n";
  for (size_t i = 0; i < p.layout().size(); ++i) {
    const LayoutEntry& e = p.layout()[i];
    j += fmt::format(
        "    {{\"channel\": {}, \"lag\": {}, \"offset\": {}, \"size\": {}, \"labels\": {}, \"units\": {}, "
        "\"hardware\": {}, \"source\": {}, \"description\": {}, \"bounds\": [{}, {}], \"trained_with\": {}, "
        "\"preprocessing\": {{\"clip\": {}, \"scale\": {}}}}}{}\n",
        Json(e.channel), e.lag, e.offset, e.size, JsonStrings(e.labels), JsonStrings(e.units),
        e.hardware ? "true" : "false", Json(e.source), Json(e.description), JsonNumber(e.lo), JsonNumber(e.hi),
        CorruptionJson(e.corruption), e.corruption.clip > 0 ? JsonNumber(e.corruption.clip) : "null",
        JsonNumber(e.corruption.scale), i + 1 < p.layout().size() ? "," : "");
  }
  j += "  ],\n";
  j += fmt::format("  \"action\": {{\"dim\": {}, \"output\": {}, \"entries\": [\n", p.act_dim(),
                   Json("deterministic: mid + half * tanh(mean) with mid, half of each actuator's ctrlrange"));
  const std::vector<std::string> names = p.action_names();
  for (int a = 0; a < p.act_dim(); ++a) {
    const double lo = m.actuator_ctrlrange[2 * a], hi = m.actuator_ctrlrange[2 * a + 1];
    const int jnt = m.actuator_trntype[a] == mjTRN_JOINT ? m.actuator_trnid[2 * a] : -1;
    const char* jn = jnt >= 0 ? mj_id2name(&m, mjOBJ_JOINT, jnt) : nullptr;
    j += fmt::format("    {{\"index\": {}, \"actuator\": {}, \"joint\": {}, \"ctrlrange\": [{}, {}], \"gear\": {}}}{}\n",
                     a, Json(names[static_cast<size_t>(a)]), jn ? Json(jn) : "null", JsonNumber(lo), JsonNumber(hi),
                     JsonNumber(m.actuator_gear[6 * a]), a + 1 < p.act_dim() ? "," : "");
  }
  j += "  ]},\n";
  j += fmt::format("  \"policy\": {},\n  \"provenance\": {},\n  \"exported_by\": {}\n}}\n", Json(p.origin()),
                   Json(p.provenance()), Json(ProvenanceLine(CurrentProvenance())));
  return j;
}

CSources CCode(const DeployedPolicy& p, const std::string& name, std::span<const float> example_sensors) {
  const std::string n = Identifier(name, false), N = Identifier(name, true);
  const ObservationSpace& space = *p.space();
  const ActorNetwork& net = p.network();
  int widest = 1;
  for (const DenseLayer& l : net.hidden) widest = std::max(widest, l.out);
  std::vector<float> example(example_sensors.begin(), example_sensors.end());
  std::vector<float> example_action(static_cast<size_t>(p.act_dim()));
  p.Act(example, example_action);

  CSources c;
  std::string& h = c.header;
  h += fmt::format("/* {}: generated by obspace deploy from {}.\n", "policy.h", CComment(p.origin()));
  h += fmt::format(" * Task {}, space {}; {} inputs, {} actions, control dt {:g} s.\n",
                   CComment(p.config().task), CComment(space.spec().ToString()), p.obs_dim(), p.act_dim(),
                   p.task()->dt());
  h += " * C99, no heap, no dependencies beyond <math.h>. layout.json has the full contract. */\n";
  h += fmt::format("#ifndef {0}_POLICY_H_\n#define {0}_POLICY_H_\n\n#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n", N);
  h += fmt::format("#define {}_OBS_DIM {}\n#define {}_ACT_DIM {}\n", N, p.obs_dim(), N, p.act_dim());
  h += fmt::format("/* One frame o_t (the channels at lag 0), and how many frames the input stacks. */\n");
  h += fmt::format("#define {}_FRAME_DIM {}\n#define {}_HISTORY {}\n", N, space.base_dim(), N, space.history());
  h += fmt::format("#define {}_CONTROL_DT {}\n\n", N, p.task()->dt());
  h += fmt::format("/* The input, in order: {}\n", CComment(kHistoryOrder));
  h += fmt::format(" *   offset size lag  channel: units; source{}\n", p.has_preprocessing() ? "; preprocessing" : "");
  for (const LayoutEntry& e : p.layout()) {
    std::string units = e.units.empty() ? "" : e.units[0];
    for (const std::string& u : e.units) {
      if (u != units) {
        units = "per dimension: " + fmt::format("{}", fmt::join(e.units, ", "));
        break;
      }
    }
    std::string pre;
    if (e.corruption.clip > 0 || e.corruption.scale != 1.0) {
      pre = fmt::format("; clipped to +-{:g}, scaled by {:g}", e.corruption.clip, e.corruption.scale);
    }
    h += fmt::format(" *   {:>6} {:>4} {:>3}  {}: {}; {}{}{}\n", e.offset, e.size, e.lag, CComment(e.channel),
                     CComment(units), CComment(e.source), CComment(pre),
                     e.corruption.Active() && e.lag == 0 ? " (trained with corruption: layout.json)" : "");
    h += fmt::format(" *                    {}\n", CComment(fmt::format("{}", fmt::join(e.labels, " "))));
  }
  h += " */\n";
  for (const LayoutEntry& e : p.layout()) {
    if (e.lag != 0) continue;
    h += fmt::format("#define {}_OFFSET_{} {}\n#define {}_SIZE_{} {}\n", N, Identifier(e.channel, true), e.offset, N,
                     Identifier(e.channel, true), e.size);
  }
  h += fmt::format("\n/* The actions, ctrl of each actuator in its own units:\n");
  const mjModel& m = p.task()->model();
  const std::vector<std::string> names = p.action_names();
  for (int a = 0; a < p.act_dim(); ++a) {
    h += fmt::format(" *   [{}] {} in [{:g}, {:g}]\n", a, CComment(names[static_cast<size_t>(a)]),
                     m.actuator_ctrlrange[2 * a], m.actuator_ctrlrange[2 * a + 1]);
  }
  h += " */\n\n";
  h += fmt::format("/* The deterministic action for one input (obs: {0}_OBS_DIM floats, action: {0}_ACT_DIM). */\n"
                   "void {1}_act(const float* obs, float* action);\n\n", N, n);
  h += fmt::format("/* An input recorded from the simulation and the action obspace computed for it. */\n"
                   "extern const float {0}_example_obs[{1}_OBS_DIM];\nextern const float {0}_example_action[{1}_ACT_DIM];\n"
                   "/* 1 when {0}_act reproduces the example action (to 1e-5), else 0. */\nint {0}_self_check(void);\n\n",
                   n, N);
  h += fmt::format(
      "/* The history helper: keeps the input in the order above. Call reset with the first frame\n"
      " * of an episode, then push each new frame with the action sent before it. */\n"
      "typedef struct {{\n  float obs[{1}_OBS_DIM];\n}} {0}_history;\n"
      "void {0}_history_reset({0}_history* h, const float* frame);\n"
      "void {0}_history_push({0}_history* h, const float* frame, const float* last_action);\n"
      "const float* {0}_history_obs(const {0}_history* h);\n\n",
      n, N);
  h += fmt::format("#ifdef __cplusplus\n}}\n#endif\n\n#endif  /* {}_POLICY_H_ */\n", N);

  std::string& s = c.source;
  s += fmt::format("/* policy.c: generated by obspace deploy from {}.\n * {} */\n", CComment(p.origin()),
                   CComment(ProvenanceLine(CurrentProvenance())));
  s += "#include <math.h>\n#include <string.h>\n\n#include \"policy.h\"\n\n";
  s += fmt::format("/* Accumulator of the dot products: define {0}_ACC as float on a chip without a double FPU. */\n"
                   "#ifndef {0}_ACC\n#define {0}_ACC double\n#endif\n\n", N);
  for (size_t l = 0; l < net.hidden.size(); ++l) {
    const DenseLayer& L = net.hidden[l];
    s += fmt::format("static const float {}_w{}[{} * {}] = {{{}}};\n", n, l, L.out, L.in, CFloats(L.weight));
    s += fmt::format("static const float {}_b{}[{}] = {{{}}};\n", n, l, L.out, CFloats(L.bias));
  }
  s += fmt::format("static const float {}_mu_w[{} * {}] = {{{}}};\n", n, net.mean.out, net.mean.in, CFloats(net.mean.weight));
  s += fmt::format("static const float {}_mu_b[{}] = {{{}}};\n", n, net.mean.out, CFloats(net.mean.bias));
  s += fmt::format("static const float {}_action_mid[{}] = {{{}}};\n", n, p.act_dim(), CFloats(p.action_mid()));
  s += fmt::format("static const float {}_action_half[{}] = {{{}}};\n", n, p.act_dim(), CFloats(p.action_half()));
  if (p.has_preprocessing()) {
    s += fmt::format("static const float {}_clip_lo[{}] = {{{}}};\n", n, p.obs_dim(), CFloats(p.clip_lo()));
    s += fmt::format("static const float {}_clip_hi[{}] = {{{}}};\n", n, p.obs_dim(), CFloats(p.clip_hi()));
    s += fmt::format("static const float {}_scale[{}] = {{{}}};\n", n, p.obs_dim(), CFloats(p.scale()));
  }
  s += fmt::format("const float {}_example_obs[{}_OBS_DIM] = {{{}}};\n", n, N, CFloats(example));
  s += fmt::format("const float {}_example_action[{}_ACT_DIM] = {{{}}};\n\n", n, N, CFloats(example_action));
  s += fmt::format(
      "/* y = W x + b (W row-major, out x in), then ReLU when relu is 1. */\n"
      "static void {0}_dense(const float* w, const float* b, int in, int out, const float* x, float* y, int relu) {{\n"
      "  int o, i;\n"
      "  for (o = 0; o < out; ++o) {{\n"
      "    const float* row = w + (long)o * in;\n"
      "    {1}_ACC sum = 0;\n"
      "    for (i = 0; i < in; ++i) sum += ({1}_ACC)row[i] * x[i];\n"
      "    sum += b[o];\n"
      "    y[o] = (relu && sum < 0) ? 0.0f : (float)sum;\n"
      "  }}\n"
      "}}\n\n",
      n, N);
  s += fmt::format("void {}_act(const float* obs, float* action) {{\n", n);
  s += fmt::format("  float a[{}], b[{}], mu[{}_ACT_DIM];\n  int k;\n", widest, widest, N);
  std::string x = "obs";
  if (p.has_preprocessing()) {
    s += fmt::format("  float in[{0}_OBS_DIM];\n  for (k = 0; k < {0}_OBS_DIM; ++k) {{\n"
                     "    float v = obs[k] < {1}_clip_lo[k] ? {1}_clip_lo[k] : obs[k];\n"
                     "    v = v > {1}_clip_hi[k] ? {1}_clip_hi[k] : v;\n    in[k] = v * {1}_scale[k];\n  }}\n",
                     N, n);
    x = "in";
  }
  for (size_t l = 0; l < net.hidden.size(); ++l) {
    const std::string out = l % 2 == 0 ? "a" : "b";
    s += fmt::format("  {}_dense({}_w{}, {}_b{}, {}, {}, {}, {}, 1);\n", n, n, l, n, l, net.hidden[l].in,
                     net.hidden[l].out, x, out);
    x = out;
  }
  s += fmt::format("  {0}_dense({0}_mu_w, {0}_mu_b, {1}, {2}, {3}, mu, 0);\n", n, net.mean.in, p.act_dim(), x);
  s += fmt::format("  for (k = 0; k < {0}_ACT_DIM; ++k) action[k] = (float)({1}_action_mid[k] + "
                   "(double){1}_action_half[k] * tanh((double)mu[k]));\n", N, n);
  s += "}\n\n";
  s += fmt::format(
      "int {0}_self_check(void) {{\n"
      "  float action[{1}_ACT_DIM];\n  int k;\n"
      "  {0}_act({0}_example_obs, action);\n"
      "  for (k = 0; k < {1}_ACT_DIM; ++k) {{\n"
      "    const float d = fabsf(action[k] - {0}_example_action[k]);\n"
      "    if (!(d <= 1e-5f * (1.0f + fabsf({0}_example_action[k])))) return 0;\n"
      "  }}\n  return 1;\n}}\n\n",
      n, N);
  const int frame = space.base_dim(), hist = space.history(), nu = p.act_dim();
  s += fmt::format(
      "void {0}_history_reset({0}_history* h, const float* frame) {{\n"
      "  int k;\n"
      "  for (k = 0; k < {1}_HISTORY; ++k) memcpy(h->obs + k * {1}_FRAME_DIM, frame, sizeof(float) * {1}_FRAME_DIM);\n"
      "  for (k = {1}_HISTORY * {1}_FRAME_DIM; k < {1}_OBS_DIM; ++k) h->obs[k] = 0.0f;\n"
      "}}\n\n"
      "void {0}_history_push({0}_history* h, const float* frame, const float* last_action) {{\n",
      n, N);
  if (hist > 1) {
    s += fmt::format(
        "  /* Older frames move one place back (the oldest drops out), then the actions. */\n"
        "  memmove(h->obs + {0}, h->obs, sizeof(float) * {1});\n"
        "  memmove(h->obs + {2} + {3}, h->obs + {2}, sizeof(float) * {4});\n"
        "  memcpy(h->obs + {2}, last_action, sizeof(float) * {3});\n",
        frame, (hist - 1) * frame, hist * frame, nu, (hist - 2) * nu);
  } else {
    s += "  (void)last_action;  /* one frame: no action history */\n";
  }
  s += fmt::format("  memcpy(h->obs, frame, sizeof(float) * {}_FRAME_DIM);\n}}\n\n", N);
  s += fmt::format("const float* {0}_history_obs(const {0}_history* h) {{ return h->obs; }}\n", n);
  return c;
}

DeployFiles WriteDeployment(const DeployedPolicy& p, const std::string& out_dir, const std::string& name) {
  const fs::path out(out_dir);
  std::error_code ec;
  if (fs::exists(out) && !fs::is_directory(out)) {
    throw std::invalid_argument(fmt::format("--out '{}' is a file; give a folder to write the deployment into", out_dir));
  }
  if (fs::is_directory(out) && !fs::is_empty(out, ec) && !fs::exists(out / "layout.json")) {
    throw std::invalid_argument(fmt::format("--out '{}' holds other files (no layout.json of an earlier deployment); "
                                            "give a new or empty folder", out_dir));
  }
  // One recorded input for the C file's example.
  const std::vector<float> inputs = RecordSensorInputs(p, 1, 0, 5);
  const std::span<const float> example(inputs.data() + (inputs.size() - static_cast<size_t>(p.obs_dim())),
                                       static_cast<size_t>(p.obs_dim()));
  const std::string onnx = OnnxModel(p);
  const CSources c = CCode(p, name, example);
  const std::string layout = LayoutJson(p);
  // Written whole into a sibling folder, then swapped in: never half-written.
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  const fs::path tmp = parent / fmt::format(".{}.tmp-{}", out.filename().string(), getpid());
  fs::remove_all(tmp, ec);
  try {
    if (!fs::create_directory(tmp, ec) || ec) {
      throw std::invalid_argument(fmt::format("cannot write into '{}': {}", parent.string(),
                                              ec ? ec.message() : "the folder cannot be made"));
    }
    WriteFileAtomic((tmp / "policy.onnx").string(), onnx);
    WriteFileAtomic((tmp / "policy.h").string(), c.header);
    WriteFileAtomic((tmp / "policy.c").string(), c.source);
    WriteFileAtomic((tmp / "layout.json").string(), layout);
    if (fs::exists(out)) fs::remove_all(out);
    fs::rename(tmp, out);
  } catch (const std::invalid_argument&) {
    fs::remove_all(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    fs::remove_all(tmp, ec);
    throw std::invalid_argument(fmt::format("cannot write the deployment to '{}': {}", out_dir, e.what()));
  }
  return {(out / "policy.onnx").string(), (out / "policy.h").string(), (out / "policy.c").string(),
          (out / "layout.json").string()};
}

std::vector<float> RecordSensorInputs(const DeployedPolicy& p, int episodes, uint64_t seed, int max_steps) {
  Env env(p.task(), p.space());
  std::vector<float> out, action(static_cast<size_t>(p.act_dim())), sensors(static_cast<size_t>(p.obs_dim()));
  for (int e = 0; e < episodes; ++e) {
    std::span<const float> obs = env.Reset(seed + static_cast<uint64_t>(e));
    for (int t = 0; t < max_steps; ++t) {
      p.ToSensors(obs, sensors);
      out.insert(out.end(), sensors.begin(), sensors.end());
      p.Predict(obs, action);
      const StepResult r = env.Step(action);
      if (r.terminated || r.truncated) break;
      obs = r.observation;
    }
  }
  return out;
}

ParityReport VerifyDeployment(const DeployedPolicy& p, const DeployFiles& files, const std::string& name,
                              int episodes, uint64_t seed, int max_steps) {
  ParityReport rep;
  const int od = p.obs_dim(), ad = p.act_dim();
  // obspace's own policy (the backend that evaluation and play use) acts in
  // the episodes; its observations become the deployed inputs.
  const fs::path origin = fs::is_directory(p.origin()) ? fs::path(p.origin()) : fs::path(p.origin()).parent_path();
  const std::unique_ptr<LoadedPolicy> lp = LoadPolicy(origin.string());
  Env env(p.task(), p.space());
  std::vector<float> inputs, reference, action(static_cast<size_t>(ad)), sensors(static_cast<size_t>(od));
  for (int e = 0; e < episodes; ++e) {
    std::span<const float> obs = env.Reset(seed + static_cast<uint64_t>(e));
    for (int t = 0; t < max_steps; ++t) {
      lp->policy(obs, action);
      p.ToSensors(obs, sensors);
      inputs.insert(inputs.end(), sensors.begin(), sensors.end());
      reference.insert(reference.end(), action.begin(), action.end());
      const StepResult r = env.Step(action);
      if (r.terminated || r.truncated) break;
      obs = r.observation;
    }
  }
  const int n = static_cast<int>(reference.size()) / ad;
  rep.observations = n;
  auto max_diff = [&](const std::vector<float>& got) {
    double d = 0.0;
    for (size_t i = 0; i < reference.size(); ++i) {
      const double x = std::abs(static_cast<double>(got[i]) - reference[i]);
      d = std::isfinite(x) ? std::max(d, x) : std::numeric_limits<double>::infinity();
    }
    return d;
  };
  std::string tmpl = (fs::temp_directory_path() / "obspace-verify-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot make a temporary folder for the parity check");
  const fs::path tmp(tmpl);
  // Removed on every way out.
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{tmp};
  const std::string in_path = (tmp / "inputs.f32").string();
  {
    std::ofstream f(in_path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(inputs.data()), static_cast<std::streamsize>(inputs.size() * 4));
  }
  auto read_f32 = [](const std::string& path, size_t count) {
    std::vector<float> v(count, std::numeric_limits<float>::quiet_NaN());
    std::ifstream f(path, std::ios::binary);
    f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(count * 4));
    return v;
  };
  auto log_tail = [](const std::string& path) {
    std::string t;
    try {
      t = ReadTextFile(path);
    } catch (const std::exception&) {
    }
    while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
    const size_t nl = t.rfind('\n');
    return nl == std::string::npos ? t : t.substr(nl + 1);
  };

  auto first_error = [&](const std::string& path) {
    std::string t;
    try {
      t = ReadTextFile(path);
    } catch (const std::exception&) {
    }
    const size_t at = t.find("error");
    if (at == std::string::npos) return log_tail(path);
    const size_t b = t.rfind('\n', at), e = t.find('\n', at);
    return t.substr(b == std::string::npos ? 0 : b + 1, e == std::string::npos ? std::string::npos : e - b - 1);
  };
  // The C code, compiled by the system's compiler with a small driver.
  const std::string nm = Identifier(name, false), NM = Identifier(name, true);
  const std::string driver = fmt::format(
      "#include <stdio.h>\n#include \"policy.h\"\n"
      "int main(int argc, char** argv) {{\n"
      "  float obs[{1}_OBS_DIM], action[{1}_ACT_DIM];\n"
      "  FILE* in; FILE* out;\n"
      "  if (argc != 3) return 2;\n"
      "  in = fopen(argv[1], \"rb\"); out = fopen(argv[2], \"wb\");\n"
      "  if (!in || !out) return 2;\n"
      "  while (fread(obs, sizeof(float), {1}_OBS_DIM, in) == {1}_OBS_DIM) {{\n"
      "    {0}_act(obs, action);\n    fwrite(action, sizeof(float), {1}_ACT_DIM, out);\n  }}\n"
      "  fclose(in); fclose(out);\n"
      "  printf(\"self_check %d\\n\", {0}_self_check());\n"
      "  return {0}_self_check() ? 0 : 3;\n}}\n",
      nm, NM);
  WriteFileAtomic((tmp / "driver.c").string(), driver);
  const char* cc_env = std::getenv("CC");
  const std::string cc = cc_env && cc_env[0] ? cc_env : "cc";
  const std::vector<std::string> compile = {cc,  "-std=c99", "-pedantic", "-Wall", "-Wextra", "-O2",
                                            "-I" + fs::path(files.header).parent_path().string(),
                                            "-o", (tmp / "driver").string(), (tmp / "driver.c").string(),
                                            files.source, "-lm"};
  const int crc = RunToEnd(compile, (tmp / "cc.log").string());
  if (crc == 127) {
    rep.c_note = fmt::format("no C compiler '{}' (set CC)", cc);
  } else if (crc != 0) {
    rep.c_note = fmt::format("'{}' failed (exit {}): {}", cc, crc, first_error((tmp / "cc.log").string()));
  } else {
    const std::string c_out = (tmp / "c.f32").string();
    const int rrc = RunToEnd({(tmp / "driver").string(), in_path, c_out}, (tmp / "run.log").string());
    rep.self_check = rrc == 0;
    if (rrc != 0 && rrc != 3) {
      rep.c_note = fmt::format("the compiled policy failed (exit {})", rrc);
    } else {
      rep.c_max_diff = max_diff(read_f32(c_out, reference.size()));
      rep.c_note = fmt::format("{} -std=c99 -O2{}", cc, rep.self_check ? ", self-check passed" : ", self-check FAILED");
    }
  }

  // The ONNX model: onnxruntime in a Python that has it, else obspace's reader.
  const std::string script =
      "import sys\n"
      "import numpy as np\n"
      "import onnxruntime as ort\n"
      "s = ort.InferenceSession(sys.argv[1], providers=['CPUExecutionProvider'])\n"
      "x = np.fromfile(sys.argv[2], dtype=np.float32).reshape(-1, int(sys.argv[3]))\n"
      "y = s.run(['actions'], {'obs': x})[0].astype(np.float32)\n"
      "y.tofile(sys.argv[4])\n"
      "print('onnxruntime', ort.__version__)\n";
  WriteFileAtomic((tmp / "ort.py").string(), script);
  std::vector<std::string> pythons;
  if (const char* py = std::getenv("OBSPACE_PYTHON"); py && py[0]) pythons.push_back(py);
#ifdef OBSPACE_SOURCE_DIR
  if (fs::exists(OBSPACE_SOURCE_DIR "/.venv/bin/python")) pythons.push_back(OBSPACE_SOURCE_DIR "/.venv/bin/python");
#endif
  pythons.push_back("python3");
  const std::string ort_out = (tmp / "onnx.f32").string();
  for (const std::string& py : pythons) {
    const int prc = RunToEnd({py, (tmp / "ort.py").string(), files.onnx, in_path, std::to_string(od), ort_out},
                             (tmp / "ort.log").string());
    if (prc == 0) {
      rep.onnx_max_diff = max_diff(read_f32(ort_out, reference.size()));
      rep.onnx_note = fmt::format("{} in {}", log_tail((tmp / "ort.log").string()), py);
      break;
    }
  }
  if (rep.onnx_max_diff < 0) {
    const std::string bytes = ReadTextFile(files.onnx);
    rep.onnx_max_diff = max_diff(EvaluateOnnx(bytes, inputs, n));
    rep.onnx_note = fmt::format("obspace's ONNX reader (no Python with onnxruntime among: {})", fmt::join(pythons, ", "));
  }
  return rep;
}

}  // namespace obspace
