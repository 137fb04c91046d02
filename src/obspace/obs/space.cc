#include "obspace/obs/space.h"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "obspace/sim/default_observation.h"
#include "obspace/util/numbers.h"
#include "obspace/util/yaml.h"

namespace obspace {
namespace {

// The paper's observation spaces (section "Observation Spaces").
const std::vector<Preset>& PresetTable() {
  static const std::vector<Preset> kPresets = {
      {"rs", "raw sensors: encoders + IMU", {"q_jt", "q_jt_dot", "theta", "theta_dot", "c1_ddot"}},
      {"gc", "generalized coordinates and velocities", {"q", "q_dot"}},
      {"mc", "maximal coordinates: every body's COM, COM velocity, orientation", {"c_i", "c_i_dot", "r_i"}},
      {"oai", "Gym's default observation (OpenAI)", {"oai"}},
      {"rs+c", "RS + contact flags", {"q_jt", "q_jt_dot", "theta", "theta_dot", "c1_ddot", "contact"}},
      {"rs+cp", "RS + every body's COM position", {"q_jt", "q_jt_dot", "theta", "theta_dot", "c1_ddot", "c_i"}},
      {"ours", "RS + root height + root velocity (the paper's result)", {"q_jt", "q_jt_dot", "theta", "theta_dot", "c1_ddot", "z", "c1_dot"}},
      {"ours+x", "Ours + the malicious root x", {"q_jt", "q_jt_dot", "theta", "theta_dot", "c1_ddot", "z", "c1_dot", "x"}},
  };
  return kPresets;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string Trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

const Preset* FindPreset(std::string_view name) {
  const std::string key = Lower(name);
  for (const Preset& p : PresetTable())
    if (key == p.name) return &p;
  return nullptr;
}

std::string PresetNameList() {
  std::string out;
  for (const Preset& p : PresetTable()) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

std::string AllChannelNames() {
  std::string out;
  // The sensor row is a family, named sensor:<name of a <sensor>>.
  for (const ChannelDef& c : Channels()) {
    out += (out.empty() ? "" : ", ") +
           (c.group == ChannelGroup::kSensor ? std::string(kSensorPrefix) + "<name of the model's <sensor>>"
                                             : std::string(c.name));
  }
  return out;
}

// Adds a request unless a channel of that name is already in the spec.
void AddUnique(SpaceSpec& spec, ChannelRequest req) {
  if (!spec.Has(req.name)) spec.channels.push_back(std::move(req));
}

// A task's own version of preset `name`, or null.
const NamedChannels* TaskPreset(const TaskPresetList* tp, std::string_view name) {
  if (tp == nullptr) return nullptr;
  const std::string key = Lower(name);
  for (const NamedChannels& p : *tp)
    if (Lower(p.name) == key) return &p;
  return nullptr;
}

void ExpandItems(const std::vector<std::string>& items, const TaskPresetList* tp, SpaceSpec& spec, int depth);

void ExpandPreset(const Preset& p, SpaceSpec& spec, const TaskPresetList* tp = nullptr, int depth = 0) {
  if (const NamedChannels* own = TaskPreset(tp, p.name)) {
    ExpandItems(own->items, tp, spec, depth + 1);
    return;
  }
  // A paper preset built on one the task redefines (rs+c, ours and ours+x
  // are RS plus more): the task's version, then the rest.
  const Preset* base = nullptr;
  for (const Preset& q : PresetTable()) {
    if (&q == &p || !TaskPreset(tp, q.name) || q.channels.size() >= p.channels.size()) continue;
    if (!std::equal(q.channels.begin(), q.channels.end(), p.channels.begin(),
                    [](const char* a, const char* b) { return std::string_view(a) == b; })) continue;
    if (!base || q.channels.size() > base->channels.size()) base = &q;
  }
  size_t from = 0;
  if (base) {
    ExpandItems(TaskPreset(tp, base->name)->items, tp, spec, depth + 1);
    from = base->channels.size();
  }
  for (size_t i = from; i < p.channels.size(); ++i) AddUnique(spec, ChannelRequest{p.channels[i], {}, /*from_preset=*/true});
}

static_assert(kMaxHistory == 64, "CorruptionFields()'s delay range names 64");

void SetOption(ChannelRequest& req, const std::string& key, const std::string& value) {
  for (const ChannelOptionField& f : ChannelOptionFields()) {
    if (key != f.key) continue;
    const std::optional<double> v = f.Read(value);
    if (!v) {
      throw std::invalid_argument("channel '" + req.name + "': bad value '" + value + "' for option '" + key + "' (" +
                                  f.valid + ")");
    }
    f.Set(req.options, *v);
    return;
  }
  bool set = false;
  try {
    set = SetCorruptionField(req.options.corruption, key, value);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("channel '" + req.name + "': " + e.what());
  }
  if (!set) {
    std::string keys;
    for (const ChannelOptionField& f : ChannelOptionFields()) keys += std::string(f.key) + ", ";
    throw std::invalid_argument("channel '" + req.name + "': unknown option '" + key + "'; valid options: " + keys +
                                CorruptionKeys());
  }
}

// One item: a preset name, or a channel name with optional "(k=v;k=v)" options.
void ParseItem(const std::string& item, SpaceSpec& spec, const TaskPresetList* tp = nullptr) {
  if (const Preset* p = FindPreset(item)) {
    ExpandPreset(*p, spec, tp);
    return;
  }
  if (const NamedChannels* own = TaskPreset(tp, item)) {
    ExpandItems(own->items, tp, spec, 0);
    return;
  }
  ChannelRequest req;
  const size_t open = item.find('(');
  req.name = Trim(item.substr(0, open));
  if (open != std::string::npos) {
    if (item.back() != ')') throw std::invalid_argument("space item '" + item + "' lacks a closing ')'");
    const std::string body = item.substr(open + 1, item.size() - open - 2);
    size_t start = 0;
    while (start <= body.size()) {
      size_t end = body.find_first_of(";,", start);
      if (end == std::string::npos) end = body.size();
      const std::string kv = Trim(body.substr(start, end - start));
      if (!kv.empty()) {
        const size_t eq = kv.find('=');
        if (eq == std::string::npos) {
          throw std::invalid_argument("space item '" + item + "': option '" + kv + "' is not key=value");
        }
        SetOption(req, Trim(kv.substr(0, eq)), Trim(kv.substr(eq + 1)));
      }
      start = end + 1;
    }
  }
  if (FindChannel(req.name) == nullptr) {
    throw std::invalid_argument("unknown channel or preset '" + req.name + "'; presets: " +
                                PresetNameList() + "; channels: " + AllChannelNames());
  }
  if (spec.Has(req.name)) throw std::invalid_argument("channel '" + req.name + "' is listed twice");
  spec.channels.push_back(std::move(req));
}

void ExpandItems(const std::vector<std::string>& items, const TaskPresetList* tp, SpaceSpec& spec, int depth) {
  if (depth > 8) {
    throw std::invalid_argument("the task's presets refer to each other in a cycle (a preset's items may name "
                                "channels and other presets, not itself through them)");
  }
  for (const std::string& item : items) {
    if (const Preset* p = FindPreset(item)) {
      ExpandPreset(*p, spec, tp, depth + 1);
    } else if (const NamedChannels* own = TaskPreset(tp, item)) {
      ExpandItems(own->items, tp, spec, depth + 1);
    } else {
      SpaceSpec one;
      ParseItem(item, one);
      for (ChannelRequest& r : one.channels) {
        r.from_preset = true;
        AddUnique(spec, std::move(r));
      }
    }
  }
}

// `@realistic`: what the paper's hardware channels suffer on a typical
// robot (docs/observations.md lists the numbers and their sources). A
// channel with a corruption of its own keeps it.
struct RealisticRow {
  const char* channel;
  Corruption corruption;
};
const RealisticRow kRealistic[] = {
    // 12-bit absolute encoder: 2 pi / 4096 rad per count.
    {"q_jt", {.quant = 6.283185307179586 / 4096}},
    // Joint velocity by differencing that encoder over a control step.
    {"q_jt_dot", {.noise = 0.1}},
    // Orientation from the IMU's filter: 0.3 deg noise, 0.6 deg offset.
    {"theta", {.noise = 0.005, .bias = 0.01}},
    // MEMS gyro (BMI088 class): 0.014 deg/s/sqrt(Hz) at 100 Hz; +-1 deg/s offset.
    {"theta_dot", {.noise = 0.0025, .bias = 0.017}},
    // MEMS accelerometer (BMI088 class): 175 ug/sqrt(Hz) at 100 Hz; 20 mg offset.
    {"c1_ddot", {.noise = 0.017, .bias = 0.2}},
    // Contact switches: a lost reading 1% of steps.
    {"contact", {.dropout = 0.01}},
};

void ApplyRealistic(SpaceSpec& spec) {
  for (ChannelRequest& r : spec.channels) {
    if (r.options.corruption.Active()) continue;
    for (const RealisticRow& row : kRealistic)
      if (r.name == row.channel) r.options.corruption = row.corruption;
  }
}

int ParseHistory(const std::string& text) {
  const std::optional<int64_t> n = ReadInteger(text);
  if (!n || *n < 1 || *n > kMaxHistory) {
    throw std::invalid_argument("history '" + text + "' must be an integer in [1, " + std::to_string(kMaxHistory) +
                                "]");
  }
  return static_cast<int>(*n);
}

}  // namespace

std::span<const Preset> Presets() { return PresetTable(); }

bool SpaceSpec::Has(std::string_view channel) const {
  return std::any_of(channels.begin(), channels.end(),
                     [&](const ChannelRequest& r) { return r.name == channel; });
}

namespace {

// The longest preset the channel list starts with (plain channels, no options).
const Preset* PresetPrefix(const std::vector<ChannelRequest>& channels) {
  const Preset* best = nullptr;
  for (const Preset& p : PresetTable()) {
    if (p.channels.size() > channels.size() || (best && p.channels.size() <= best->channels.size())) continue;
    bool prefix = true;
    for (size_t i = 0; i < p.channels.size() && prefix; ++i) {
      prefix = channels[i].name == p.channels[i] && channels[i].options.Plain();
    }
    if (prefix) best = &p;
  }
  return best;
}

}  // namespace

SpaceSpec SpaceSpec::Canonical() const {
  SpaceSpec out = *this;
  const Preset* best = PresetPrefix(channels);
  const size_t k = best ? best->channels.size() : 0;
  for (size_t i = 0; i < out.channels.size(); ++i) {
    // After the prefix, an option-free item that names a preset ("oai" is
    // both a preset and a channel) parses as that preset's expansion.
    const ChannelRequest& r = out.channels[i];
    const bool plain = r.options.Plain();
    out.channels[i].from_preset = i < k || (plain && FindPreset(r.name) != nullptr);
  }
  out.name = best && k == channels.size() ? std::string(best->name) : "custom";
  return out;
}

std::string SpaceSpec::ToString() const {
  // Name the longest preset the channel list starts with ("rs", "ours+x",
  // "ours,noise(dim=3)@h2"): readable in stores and legends, and it parses
  // back to the same channels.
  const Preset* best = PresetPrefix(channels);
  std::string out = best ? best->name : "";
  for (size_t c = best ? best->channels.size() : 0; c < channels.size(); ++c) {
    const ChannelRequest& r = channels[c];
    if (!out.empty()) out += ",";
    out += r.name;
    std::string opts;
    for (const ChannelOptionField& f : ChannelOptionFields()) {
      const double v = f.Get(r.options);
      if (v == 0.0) continue;
      // {} prints the shortest text that parses back to the same double.
      opts += (opts.empty() ? "" : ";") + std::string(f.key) + "=" +
              (f.integer ? std::to_string(r.options.*f.integer) : fmt::format("{}", v));
    }
    const std::string corruption = CorruptionText(r.options.corruption);
    if (!corruption.empty()) opts += (opts.empty() ? "" : ";") + corruption;
    if (!opts.empty()) out += "(" + opts + ")";
  }
  if (history > 1) out += "@h" + std::to_string(history);
  if (realistic) out += "@realistic";
  return out;
}

SpaceSpec ParseSpaceSpec(std::string_view text_in, const TaskPresetList* task_presets) {
  std::string text = Trim(text_in);
  SpaceSpec spec;
  // "@realistic" (before or after "@hN"): the hardware channels' realistic
  // corruption (kRealistic), applied when the space is built on a task.
  const size_t real = text.find("@realistic");
  if (real != std::string::npos &&
      (real + 10 == text.size() || text.compare(real + 10, 2, "@h") == 0)) {
    spec.realistic = true;
    text = Trim(text.erase(real, 10));
  }
  const size_t at = text.rfind("@h");
  if (at != std::string::npos && text.find(')', at) == std::string::npos) {
    spec.history = ParseHistory(text.substr(at + 2));
    text = Trim(text.substr(0, at));
  }
  if (text.empty()) {
    throw std::invalid_argument("empty observation space; give a preset (" + PresetNameList() +
                                ") or a comma-separated channel list");
  }
  // Split on commas outside parentheses.
  int depth = 0;
  std::string cur;
  std::vector<std::string> items;
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      items.push_back(Trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  items.push_back(Trim(cur));
  for (const std::string& item : items) {
    if (item.empty()) throw std::invalid_argument("observation space '" + text + "' has an empty item");
    ParseItem(item, spec, task_presets);
  }
  if (items.size() == 1 && (FindPreset(items[0]) || TaskPreset(task_presets, items[0]))) spec.name = Lower(items[0]);
  return spec;
}

SpaceSpec SpaceSpecFromYaml(const YAML::Node& node) {
  if (node.IsScalar()) return ParseSpaceSpec(node.as<std::string>());
  if (!node.IsMap()) throw std::invalid_argument("space must be a string or a map (preset, channels, history)");
  SpaceSpec spec;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key != "preset" && key != "channels" && key != "add" && key != "remove" && key != "history" &&
        key != "name" && key != "corruption") {
      throw std::invalid_argument("space: unknown key '" + key +
                                  "'; valid keys: preset, channels, add, remove, history, name, corruption");
    }
  }
  if (node["preset"]) {
    const std::string p = node["preset"].as<std::string>();
    const Preset* preset = FindPreset(p);
    if (!preset) throw std::invalid_argument("space: unknown preset '" + p + "'; presets: " + PresetNameList());
    ExpandPreset(*preset, spec);
    spec.name = preset->name;
  }
  for (const char* list : {"channels", "add"}) {
    if (!node[list]) continue;
    if (!node[list].IsSequence()) throw std::invalid_argument(std::string("space: '") + list + "' must be a list");
    for (const auto& item : node[list]) {
      if (item.IsScalar()) {
        ParseItem(item.as<std::string>(), spec);
      } else if (item.IsMap() && item["name"]) {
        std::string text = item["name"].as<std::string>();
        std::string opts;
        for (const auto& kv : item) {
          const std::string k = kv.first.as<std::string>();
          if (k == "name") continue;
          opts += (opts.empty() ? "" : ";") + k + "=" + kv.second.as<std::string>();
        }
        ParseItem(opts.empty() ? text : text + "(" + opts + ")", spec);
      } else {
        throw std::invalid_argument("space: a channel entry must be a name or a map with 'name'");
      }
    }
    spec.name = node["preset"] ? spec.name + "+custom" : "custom";
  }
  if (node["remove"]) {
    for (const auto& item : node["remove"]) {
      const std::string n = item.as<std::string>();
      if (!spec.Has(n)) throw std::invalid_argument("space: cannot remove '" + n + "': not in the space");
      std::erase_if(spec.channels, [&](const ChannelRequest& r) { return r.name == n; });
    }
  }
  if (node["name"]) spec.name = node["name"].as<std::string>();
  if (node["history"]) spec.history = ParseHistory(node["history"].as<std::string>());
  if (node["corruption"]) {
    const std::string c = node["corruption"].as<std::string>();
    if (c != "realistic" && c != "none") {
      throw std::invalid_argument("space: corruption '" + c + "' is unknown; valid: realistic, none");
    }
    spec.realistic = c == "realistic";
  }
  if (spec.channels.empty()) throw std::invalid_argument("space: no channels given (preset or channels)");
  return spec;
}

SpaceSpec LoadSpaceSpecFile(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path, "space");
  return WithKeyPaths(root, "space file '" + path + "'",
                      [&] { return SpaceSpecFromYaml(root["space"] ? root["space"] : root); });
}

std::shared_ptr<const ObservationSpace> ObservationSpace::Build(const mjModel& m, const DefaultObservationSource* task,
                                                                const SpaceSpec& spec) {
  if (spec.history < 1 || spec.history > kMaxHistory) {
    throw std::invalid_argument("history " + std::to_string(spec.history) + " must be in [1, " +
                                std::to_string(kMaxHistory) + "]");
  }
  SpaceSpec own = spec;
  if (task && !task->TaskPresets().empty()) {
    // The task redefines presets (its RS of its own sensors): the spec's
    // text, read with them, is the space on this task.
    try {
      own = ParseSpaceSpec(spec.ToString(), &task->TaskPresets());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("space '" + spec.ToString() + "' with the task's own presets: " + e.what());
    }
    own.name = spec.name;
  }
  if (own.realistic) {
    // On the channels the task's presets gave (a channel's own corruption
    // stays); a model's sensor gets its MJCF noise attribute as Gaussian noise.
    ApplyRealistic(own);
    for (ChannelRequest& r : own.channels) {
      if (!r.name.starts_with(kSensorPrefix) || r.options.corruption.Active()) continue;
      const int id = ResolveChannelObject(m, r.name);
      if (m.sensor_noise[id] > 0) r.options.corruption.noise = m.sensor_noise[id];
    }
    own.realistic = false;
  }
  return BuildResolved(m, task, own);
}

std::shared_ptr<const ObservationSpace> ObservationSpace::BuildResolved(const mjModel& m,
                                                                        const DefaultObservationSource* task,
                                                                        const SpaceSpec& spec) {
  auto s = std::shared_ptr<ObservationSpace>(new ObservationSpace());
  s->spec_ = spec;
  s->info_ = ObsModelInfo::Resolve(m, task);
  s->nu_ = m.nu;
  s->spec_.channels.clear();
  int offset = 0;
  for (const ChannelRequest& req : spec.channels) {
    const ChannelDef* def = FindChannel(req.name);
    if (def == nullptr) {
      throw std::invalid_argument("unknown channel '" + req.name + "'; valid channels here: " +
                                  ChannelNameList(m, s->info_));
    }
    if (s->spec_.Has(req.name)) throw std::invalid_argument("channel '" + req.name + "' is listed twice");
    ChannelOptions resolved = req.options;
    const int object = resolved.object = ResolveChannelObject(m, req.name);
    const int n = def->dim(m, s->info_, resolved);
    if (n == 0) {
      if (req.from_preset) continue;  // e.g. contact flags on a model without contact sites
      throw std::invalid_argument("channel '" + req.name + "' has no dimensions on this model (" +
                                  def->description + "); valid channels here: " +
                                  ChannelNameList(m, s->info_));
    }
    ChannelSlice slice;
    slice.channel = req.name;
    slice.offset = offset;
    slice.size = n;
    slice.def = def;
    slice.options = req.options;
    slice.options.object = object;
    def->labels(m, s->info_, slice.options, slice.labels);
    if (static_cast<int>(slice.labels.size()) != n) {
      throw std::logic_error("channel '" + req.name + "' produced " + std::to_string(slice.labels.size()) +
                             " labels for " + std::to_string(n) + " dimensions");
    }
    offset += n;
    s->stage_ = std::max(s->stage_, def->stage);
    if (def == FindChannel("contact_count")) {
      s->counts_contacts_ = true;
      s->contact_count_threshold_ = req.options.contact_threshold;
    }
    s->layout_.push_back(std::move(slice));
    s->spec_.channels.push_back(req);
  }
  if (s->layout_.empty()) throw std::invalid_argument("observation space '" + spec.ToString() + "' is empty on this model");
  // State of the corrupted channels: biases, delay rings, held values.
  for (size_t c = 0; c < s->layout_.size(); ++c) {
    const ChannelSlice& sl = s->layout_[c];
    const Corruption& k = sl.options.corruption;
    if (!k.Active()) continue;
    CorruptionSlot slot;
    slot.slice = static_cast<int>(c);
    slot.bias = s->corruption_size_;
    slot.ring = slot.bias + sl.size;
    slot.held = slot.ring + (k.delay + 1) * sl.size;
    s->corruption_size_ = slot.held + sl.size;
    s->corruption_.push_back(slot);
  }
  s->base_channels_ = static_cast<int>(s->layout_.size());
  s->base_dim_ = offset;
  // Lagged copies o_{t-1} .. o_{t-N+1}, then actions a_{t-1} .. a_{t-N+1}.
  for (int lag = 1; lag < spec.history; ++lag) {
    for (int c = 0; c < s->base_channels_; ++c) {
      ChannelSlice slice = s->layout_[c];
      slice.lag = lag;
      slice.offset = offset;
      for (std::string& l : slice.labels) l += "@t-" + std::to_string(lag);
      offset += slice.size;
      s->layout_.push_back(std::move(slice));
    }
  }
  for (int lag = 1; lag < spec.history; ++lag) {
    ChannelSlice slice;
    slice.channel = "action_history";
    slice.lag = lag;
    slice.offset = offset;
    slice.size = m.nu;
    for (int a = 0; a < m.nu; ++a) {
      const char* n = mj_id2name(&m, mjOBJ_ACTUATOR, a);
      slice.labels.push_back("a[" + (n ? std::string(n) : std::to_string(a)) + "]@t-" + std::to_string(lag));
    }
    offset += m.nu;
    s->layout_.push_back(std::move(slice));
  }
  s->dim_ = offset;
  return s;
}

std::vector<const ChannelSlice*> ObservationSpace::Find(std::string_view channel) const {
  std::vector<const ChannelSlice*> out;
  for (const ChannelSlice& s : layout_)
    if (s.channel == channel) out.push_back(&s);
  return out;
}

std::vector<int> ObservationSpace::Dims(std::string_view channel) const {
  std::vector<int> out;
  for (const ChannelSlice& s : layout_)
    if (s.channel == channel)
      for (int k = 0; k < s.size; ++k) out.push_back(s.offset + k);
  return out;
}

std::vector<std::string> ObservationSpace::Labels() const {
  std::vector<std::string> out;
  out.reserve(dim_);
  for (const ChannelSlice& s : layout_) out.insert(out.end(), s.labels.begin(), s.labels.end());
  return out;
}

SpaceSpec ObservationSpace::Restricted(const std::vector<std::string>& keep) const {
  SpaceSpec out = spec_;
  out.name = "custom";
  for (const std::string& k : keep)
    if (!spec_.Has(k)) throw std::invalid_argument("cannot keep channel '" + k + "': not in space '" + spec_.ToString() + "'");
  std::erase_if(out.channels, [&](const ChannelRequest& r) {
    return std::find(keep.begin(), keep.end(), r.name) == keep.end();
  });
  return out;
}

SpaceSpec ObservationSpace::Without(const std::vector<std::string>& drop) const {
  std::vector<std::string> keep;
  for (const std::string& d : drop)
    if (!spec_.Has(d)) throw std::invalid_argument("cannot remove channel '" + d + "': not in space '" + spec_.ToString() + "'");
  for (const ChannelRequest& r : spec_.channels)
    if (std::find(drop.begin(), drop.end(), r.name) == drop.end()) keep.push_back(r.name);
  return Restricted(keep);
}

SpaceSpec ObservationSpace::Extended(const std::vector<ChannelRequest>& add) const {
  SpaceSpec out = spec_;
  out.name = "custom";
  for (const ChannelRequest& r : add) {
    if (FindChannel(r.name) == nullptr) {
      throw std::invalid_argument("unknown channel '" + r.name + "'; valid channels: " + AllChannelNames());
    }
    AddUnique(out, r);
  }
  return out;
}

void ObservationSpace::InitRuntime(ObsRuntime& rt) const {
  rt.corruption.assign(static_cast<size_t>(corruption_size_), 0.0f);
  rt.prev_action.assign(nu_, 0.0f);
  rt.contact_count.assign(info_.touch.size(), 0.0f);
  rt.frame = 0;
}

void ObservationSpace::Refresh(const mjModel& m, mjData& d) const {
  // After mj_step, Cartesian quantities in mjData are from the start of the
  // last substep; recompute what the channels read from the current qpos/qvel.
  if (stage_ >= ChannelStage::kForward) {
    // Sensors at the current state: the whole forward pass, then cacc /
    // cfrc_* for acceleration channels. mj_forward also rewrites the
    // solver's warm start, which the next mj_step reads: keep the step's own
    // so the dynamics do not depend on the observation space.
    mjData* d_ptr = &d;
    {
      mjData* d = d_ptr;  // the stack macros name `d`
      mjMARKSTACK;
      mjtNum* warm = mj_stackAlloc(d, m.nv);
      mju_copy(warm, d->qacc_warmstart, m.nv);
      mj_forward(&m, d);
      mj_rnePostConstraint(&m, d);
      mju_copy(d->qacc_warmstart, warm, m.nv);
      mjFREESTACK;
    }
    return;
  }
  if (stage_ >= ChannelStage::kPosition) {
    mj_kinematics(&m, &d);
    mj_comPos(&m, &d);
  }
  if (stage_ >= ChannelStage::kVelocity) mj_comVel(&m, &d);
  // cacc from the refreshed velocities and the last forward pass's qacc.
  if (stage_ >= ChannelStage::kAcceleration) mj_rnePostConstraint(&m, &d);
}

void ObservationSpace::ComputeBase(const mjModel& m, const mjData& d, ObsRuntime& rt, float* out) const {
  if (counts_contacts_) {
    for (size_t k = 0; k < info_.touch.size(); ++k)
      if (d.sensordata[m.sensor_adr[info_.touch[k]]] > contact_count_threshold_) rt.contact_count[k] += 1.0f;
  }
  for (int c = 0; c < base_channels_; ++c) {
    const ChannelSlice& s = layout_[c];
    const ChannelInput in{m, d, info_, s.options, rt};
    s.def->compute(in, out + s.offset);
  }
}

void ObservationSpace::Reset(const mjModel& m, const mjData& d, ObsRuntime& rt, std::span<float> out) const {
  std::fill(rt.prev_action.begin(), rt.prev_action.end(), 0.0f);
  std::fill(rt.contact_count.begin(), rt.contact_count.end(), 0.0f);
  std::fill(rt.corruption.begin(), rt.corruption.end(), 0.0f);
  rt.frame = 0;
  ComputeBase(m, d, rt, out.data());
  Corrupt(rt, out.data(), /*reset=*/true);
  const int h = spec_.history;
  for (int lag = 1; lag < h; ++lag) std::copy_n(out.data(), base_dim_, out.data() + lag * base_dim_);
  std::fill(out.begin() + h * base_dim_, out.end(), 0.0f);
}

void ObservationSpace::Observe(const mjModel& m, const mjData& d, ObsRuntime& rt,
                               std::span<const float> action, std::span<float> out) const {
  const int h = spec_.history;
  std::copy(action.begin(), action.end(), rt.prev_action.begin());
  ++rt.frame;
  if (h > 1) {
    // Shift o_{t-1}.. right by one frame (dropping the oldest), same for actions.
    float* o = out.data();
    std::copy_backward(o, o + (h - 1) * base_dim_, o + h * base_dim_);
    float* a = o + h * base_dim_;
    std::copy_backward(a, a + (h - 2) * nu_, a + (h - 1) * nu_);
    std::copy(action.begin(), action.end(), a);
  }
  ComputeBase(m, d, rt, out.data());
  Corrupt(rt, out.data(), /*reset=*/false);
}

void ObservationSpace::Corrupt(ObsRuntime& rt, float* out, bool reset) const {
  // One fixed order of draws per step (biases at reset; then per channel:
  // noise per dimension, one dropout draw for the whole sensor), so a seed
  // gives the same corruption everywhere.
  for (const CorruptionSlot& slot : corruption_) {
    const ChannelSlice& sl = layout_[slot.slice];
    const Corruption& k = sl.options.corruption;
    const int n = sl.size;
    float* x = out + sl.offset;
    float* bias = rt.corruption.data() + slot.bias;
    float* ring = rt.corruption.data() + slot.ring;
    float* held = rt.corruption.data() + slot.held;
    const int len = k.delay + 1;
    if (reset) {
      for (int i = 0; i < n; ++i) bias[i] = k.bias > 0 ? static_cast<float>(k.bias * rt.corruption_rng.Normal()) : 0.0f;
    }
    // The measurement m_t = quant(x_t + bias + noise).
    float* m = ring + (rt.frame % len) * n;
    for (int i = 0; i < n; ++i) {
      double v = static_cast<double>(x[i]) + bias[i];
      if (k.noise > 0) v += k.noise * rt.corruption_rng.Normal();
      if (k.noise_uniform > 0) v += rt.corruption_rng.Uniform(-k.noise_uniform, k.noise_uniform);
      if (k.quant > 0) v = std::round(v / k.quant) * k.quant;
      m[i] = static_cast<float>(v);
    }
    if (reset) {
      // Before `delay` steps have passed, the first measurement is delivered.
      for (int j = 0; j < len; ++j)
        if (ring + j * n != m) std::copy_n(m, n, ring + j * n);
      std::copy_n(m, n, held);
    } else {
      const float* delivered = ring + ((rt.frame - k.delay) % len + len) % len * n;
      const bool drop = k.dropout > 0 && rt.corruption_rng.Uniform(0.0, 1.0) < k.dropout;
      if (!drop) std::copy_n(delivered, n, held);
    }
    for (int i = 0; i < n; ++i) {
      double v = held[i];
      if (k.clip > 0) v = v < -k.clip ? -k.clip : (v > k.clip ? k.clip : v);
      x[i] = static_cast<float>(v * k.scale);
    }
  }
}

}  // namespace obspace
