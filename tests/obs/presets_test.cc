// Presets and spec handling: every preset's dimension on every task (derived
// from the model), labels, history size, finiteness of every channel, error
// messages, spec text round trip, derived specs and YAML specs.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/env/env.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/rng.h"

namespace obspace {
namespace {

const char* const kTasks[] = {"hopper", "walker2d", "half_cheetah", "inverted_double_pendulum"};

// Facts of gym-tasks.md: Gym's observation size and the paper's contact sites.
const std::map<std::string, int> kOaiDim = {
    {"hopper", 11}, {"walker2d", 17}, {"half_cheetah", 17}, {"inverted_double_pendulum", 11}};
const std::map<std::string, int> kTouch = {
    {"hopper", 1}, {"walker2d", 4}, {"half_cheetah", 2}, {"inverted_double_pendulum", 0}};

std::vector<std::string> Names(const SpaceSpec& s) {
  std::vector<std::string> out;
  for (const ChannelRequest& r : s.channels) out.push_back(r.name);
  return out;
}

// Expected preset dimensions from the model: the root is body 1 with the three
// unactuated root joints of a floating base (or, for IDP, the actuated cart
// slider); every actuated joint, and every joint below the root, is an encoder.
std::map<std::string, int> ExpectedDims(const std::string& task, const mjModel& m) {
  int unactuated_root = 0;
  for (int j = 0; j < m.njnt; ++j) {
    bool actuated = false;
    for (int a = 0; a < m.nu; ++a) actuated = actuated || m.actuator_trnid[2 * a] == j;
    unactuated_root += m.jnt_bodyid[j] == 1 && !actuated;
  }
  const int nj = m.njnt - unactuated_root;
  const int nbodies = m.nbody - 1;
  const int rs = nj + nj + 3 + 3 + 3;  // q_jt, q_jt_dot, theta, theta_dot, c1_ddot
  const int ours = rs + 1 + 3;         // + z, c1_dot
  const int root_x = unactuated_root > 0 ? 1 : 0;  // a floating base's x is dropped from q
  return {{"rs", rs},
          {"gc", (m.nq - root_x) + m.nv},  // q without a floating root's x, q_dot
          {"mc", 3 * nbodies * 3},    // c_i, c_i_dot, r_i
          {"oai", kOaiDim.at(task)},
          {"rs+c", rs + kTouch.at(task)},
          {"rs+cp", rs + 3 * nbodies},
          {"ours", ours},
          {"ours+x", ours + 1}};
}

class PresetOnTask : public ::testing::TestWithParam<const char*> {};

TEST_P(PresetOnTask, EveryPresetHasTheExpectedDimensionAndLabels) {
  const std::string name = GetParam();
  auto task = TaskModel::Load(name);
  const mjModel& m = task->model();
  const auto want = ExpectedDims(name, m);
  ASSERT_EQ(want.size(), Presets().size());
  for (const Preset& p : Presets()) {
    SCOPED_TRACE(std::string(name) + " / " + p.name);
    for (int history : {1, 2}) {
      SpaceSpec spec = ParseSpaceSpec(p.name);
      spec.history = history;
      auto space = ObservationSpace::Build(*task, spec);
      EXPECT_EQ(space->base_dim(), want.at(p.name));
      EXPECT_EQ(space->dim(), history * want.at(p.name) + (history - 1) * m.nu);
      const std::vector<std::string> labels = space->Labels();
      EXPECT_EQ(labels.size(), static_cast<size_t>(space->dim()));
      EXPECT_EQ(std::set<std::string>(labels.begin(), labels.end()).size(), labels.size()) << "labels not unique";
      // "@h2" in the text is the same as spec.history = 2.
      if (history == 2) {
        const auto h2 = ObservationSpace::Build(*task, ParseSpaceSpec(std::string(p.name) + "@h2"));
        EXPECT_EQ(h2->dim(), space->dim());
      }
    }
  }
}

TEST_P(PresetOnTask, EveryChannelStaysFiniteOverARandomRollout) {
  auto task = TaskModel::Load(GetParam());
  const mjModel& m = task->model();
  const ObsModelInfo info = ObsModelInfo::Resolve(m, &task->rules());
  SpaceSpec spec;
  for (const ChannelDef& c : Channels()) {
    ChannelRequest r{c.name, {}};
    if (std::string(c.name) == "noise") r.options.dim = 3;
    if (c.dim(m, info, r.options) > 0) spec.channels.push_back(r);
  }
  spec.history = 2;
  auto space = ObservationSpace::Build(*task, spec);
  EXPECT_EQ(space->layout().size(), 2 * spec.channels.size() + 1);
  const std::vector<std::string> labels = space->Labels();
  EXPECT_EQ(std::set<std::string>(labels.begin(), labels.end()).size(), labels.size());

  Env env(task, space);
  Rng rng(17);
  auto check = [&](std::span<const float> o, int step) {
    for (size_t i = 0; i < o.size(); ++i) ASSERT_TRUE(std::isfinite(o[i])) << "step " << step << " " << labels[i];
  };
  check(env.Reset(4), -1);
  for (int k = 0; k < 300; ++k) {
    std::vector<float> a(env.action_dim());
    for (float& v : a) v = static_cast<float>(rng.Uniform(-1.0, 1.0));
    const StepResult r = env.Step(a);
    check(r.observation, k);
    if (r.terminated || r.truncated) check(env.Reset(), k);
  }
  EXPECT_EQ(env.unstable_count(), 0);
}

INSTANTIATE_TEST_SUITE_P(Tasks, PresetOnTask, ::testing::ValuesIn(kTasks),
                         [](const auto& info) { return std::string(info.param); });

TEST(Presets, PaperNumbersOnHopper) {
  auto task = TaskModel::Load("hopper");
  auto dim = [&](const char* s) { return ObservationSpace::Build(*task, ParseSpaceSpec(s))->dim(); };
  EXPECT_EQ(dim("rs"), 15);      // 3 + 3 + 3 + 3 + 3
  EXPECT_EQ(dim("gc"), 11);      // 5 + 6
  EXPECT_EQ(dim("mc"), 36);      // 4 bodies x (3 + 3 + 3)
  EXPECT_EQ(dim("oai"), 11);
  EXPECT_EQ(dim("rs+c"), 16);
  EXPECT_EQ(dim("ours"), 19);
  EXPECT_EQ(dim("ours+x"), 20);
  EXPECT_EQ(dim("rs@h2"), 2 * 15 + 3);
}

TEST(SpecErrors, UnknownChannelNamesItAndListsValidOnes) {
  try {
    ParseSpaceSpec("rs,bogus_channel");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bogus_channel"), std::string::npos) << msg;
    EXPECT_NE(msg.find("q_jt_dot"), std::string::npos) << msg;
    EXPECT_NE(msg.find("c1_ddot"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ours+x"), std::string::npos) << msg;
  }
  // Build with a hand-made spec: the list is the channels valid on this task.
  auto idp = TaskModel::Load("inverted_double_pendulum");
  SpaceSpec spec;
  spec.channels.push_back({"bogus", {}});
  try {
    ObservationSpace::Build(*idp, spec);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bogus"), std::string::npos) << msg;
    EXPECT_NE(msg.find("q_jt_dot"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("contact"), std::string::npos) << "IDP has no contact sites: " << msg;
  }
}

TEST(SpecErrors, ContactOnIdpOnlyWhenNamed) {
  auto idp = TaskModel::Load("inverted_double_pendulum");
  EXPECT_THROW(ObservationSpace::Build(*idp, ParseSpaceSpec("contact")), std::invalid_argument);
  EXPECT_THROW(ObservationSpace::Build(*idp, ParseSpaceSpec("rs,contact")), std::invalid_argument);
  EXPECT_THROW(ObservationSpace::Build(*idp, ParseSpaceSpec("contact_count")), std::invalid_argument);
  // From a preset it is dropped silently: rs+c == rs there.
  auto rsc = ObservationSpace::Build(*idp, ParseSpaceSpec("rs+c"));
  auto rs = ObservationSpace::Build(*idp, ParseSpaceSpec("rs"));
  EXPECT_EQ(rsc->dim(), rs->dim());
  EXPECT_EQ(rsc->Labels(), rs->Labels());
  EXPECT_FALSE(rsc->spec().Has("contact"));
}

TEST(SpecErrors, DuplicatesBadHistoryAndOptions) {
  EXPECT_THROW(ParseSpaceSpec("q_jt,q_jt"), std::invalid_argument);
  EXPECT_THROW(ParseSpaceSpec("rs@h0"), std::invalid_argument);
  EXPECT_THROW(ParseSpaceSpec("rs@hx"), std::invalid_argument);
  EXPECT_THROW(ParseSpaceSpec("noise(dim=0)"), std::invalid_argument);
  EXPECT_THROW(ParseSpaceSpec("noise(size=2)"), std::invalid_argument);
  EXPECT_THROW(ParseSpaceSpec(""), std::invalid_argument);
  auto task = TaskModel::Load("hopper");
  SpaceSpec s = ParseSpaceSpec("rs");
  s.history = 0;
  EXPECT_THROW(ObservationSpace::Build(*task, s), std::invalid_argument);
}

TEST(SpecText, RoundTrip) {
  for (const char* text : {"ours+x,noise(dim=3),contact(contact_threshold=2.5)@h2", "rs", "mc@h4",
                           "q,q_dot,t,frame,noise", "gc,contact_count(contact_threshold=0.25),prev_action@h3"}) {
    SCOPED_TRACE(text);
    const SpaceSpec a = ParseSpaceSpec(text);
    const SpaceSpec b = ParseSpaceSpec(a.ToString());
    EXPECT_EQ(Names(a), Names(b));
    EXPECT_EQ(a.history, b.history);
    for (size_t i = 0; i < a.channels.size(); ++i) {
      EXPECT_EQ(a.channels[i].options.dim, b.channels[i].options.dim);
      EXPECT_EQ(a.channels[i].options.contact_threshold, b.channels[i].options.contact_threshold);
    }
  }
  const SpaceSpec s = ParseSpaceSpec("ours+x,noise(dim=3)@h2");
  EXPECT_EQ(Names(s), (std::vector<std::string>{"q_jt", "q_jt_dot", "theta", "theta_dot", "c1_ddot", "z",
                                                "c1_dot", "x", "noise"}));
  EXPECT_EQ(s.channels.back().options.dim, 3);
  EXPECT_EQ(s.history, 2);
}

// The canonical text must keep a threshold the user gave (any double).
TEST(SpecText, RoundTripKeepsThresholdPrecision) {
  for (double th : {0.1234567, 1e-7}) {
    SpaceSpec a;
    a.channels.push_back({"contact", {}});
    a.channels[0].options.contact_threshold = th;
    const SpaceSpec b = ParseSpaceSpec(a.ToString());
    EXPECT_EQ(b.channels[0].options.contact_threshold, th) << a.ToString();
  }
}

TEST(DerivedSpecs, RestrictedWithoutExtended) {
  auto task = TaskModel::Load("hopper");
  auto space = ObservationSpace::Build(*task, ParseSpaceSpec("rs@h2"));
  const SpaceSpec r = space->Restricted({"theta", "q_jt"});
  EXPECT_EQ(Names(r), (std::vector<std::string>{"q_jt", "theta"}));  // spec order kept
  EXPECT_EQ(r.history, 2);
  const SpaceSpec w = space->Without({"c1_ddot", "q_jt_dot"});
  EXPECT_EQ(Names(w), (std::vector<std::string>{"q_jt", "theta", "theta_dot"}));
  EXPECT_EQ(w.history, 2);
  ChannelRequest noise{"noise", {}};
  noise.options.dim = 2;
  const SpaceSpec e = space->Extended({{"z", {}}, {"q_jt", {}}, noise});
  EXPECT_EQ(Names(e), (std::vector<std::string>{"q_jt", "q_jt_dot", "theta", "theta_dot", "c1_ddot", "z", "noise"}));
  EXPECT_EQ(e.channels.back().options.dim, 2);
  EXPECT_EQ(ObservationSpace::Build(*task, e)->base_dim(), 15 + 1 + 2);

  EXPECT_THROW(space->Restricted({"z"}), std::invalid_argument);
  EXPECT_THROW(space->Without({"z"}), std::invalid_argument);
  EXPECT_THROW(space->Extended({{"bogus", {}}}), std::invalid_argument);
}

TEST(DerivedSpecs, DimsCoverAChannelOverEveryLag) {
  // Hopper rs@h2: q_jt (3) first at lag 0; its lag-1 copy follows the 15
  // base dimensions. Dims is exactly the slices Find returns, in order.
  auto task = TaskModel::Load("hopper");
  auto space = ObservationSpace::Build(*task, ParseSpaceSpec("rs@h2"));
  const std::vector<int> d = space->Dims("q_jt");
  std::vector<int> want;
  for (const ChannelSlice* s : space->Find("q_jt"))
    for (int k = 0; k < s->size; ++k) want.push_back(s->offset + k);
  EXPECT_EQ(d, want);
  ASSERT_EQ(d.size(), 6u);
  EXPECT_EQ(d[0], 0);
  EXPECT_EQ(d[3], space->base_dim());
  EXPECT_TRUE(space->Dims("z").empty());
}

TEST(YamlSpec, PresetAddAndHistory) {
  const SpaceSpec s = SpaceSpecFromYaml(YAML::Load("{preset: rs, add: [z, {name: noise, dim: 2}], history: 2}"));
  EXPECT_EQ(Names(s), (std::vector<std::string>{"q_jt", "q_jt_dot", "theta", "theta_dot", "c1_ddot", "z", "noise"}));
  EXPECT_EQ(s.channels.back().options.dim, 2);
  EXPECT_EQ(s.history, 2);
  auto task = TaskModel::Load("hopper");
  auto space = ObservationSpace::Build(*task, s);
  EXPECT_EQ(space->dim(), 2 * (15 + 1 + 2) + 3);

  // A plain string is parsed like the CLI text; unknown keys are errors.
  EXPECT_EQ(Names(SpaceSpecFromYaml(YAML::Load("\"gc@h2\""))), (std::vector<std::string>{"q", "q_dot"}));
  EXPECT_THROW(SpaceSpecFromYaml(YAML::Load("{preset: rs, histroy: 2}")), std::invalid_argument);
}

TEST(YamlSpec, FileWithRemove) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("obs_space_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream f(path);
    f << "space:\n  preset: ours\n  remove: [c1_ddot]\n  history: 3\n";
  }
  const SpaceSpec s = LoadSpaceSpecFile(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(Names(s), (std::vector<std::string>{"q_jt", "q_jt_dot", "theta", "theta_dot", "z", "c1_dot"}));
  EXPECT_EQ(s.history, 3);
}

// Canonical() is the spec its text parses to, built without the text: the
// form a training run builds, so the space trained is the one recorded.
TEST(SpaceSpec, CanonicalIsWhatItsTextParsesTo) {
  std::vector<SpaceSpec> specs = {
      ParseSpaceSpec("q_jt,q_jt_dot,theta,theta_dot,c1_ddot"),  // spelled-out RS
      ParseSpaceSpec("rs+c"),
      ParseSpaceSpec("ours,noise(dim=3)@h2"),
      ParseSpaceSpec("z,rs"),
      ParseSpaceSpec("contact(contact_threshold=2.5),q"),
      ParseSpaceSpec("q,oai"),  // oai: a preset and a channel
      SpaceSpecFromYaml(YAML::Load("{preset: rs, add: [contact]}")),
      SpaceSpecFromYaml(YAML::Load("{preset: ours, remove: [c1_ddot], history: 3}")),
  };
  SpaceSpec manual;
  manual.channels = {{"q_jt", {}, false}, {"q_jt_dot", {}, true}, {"z", {}, false}};
  specs.push_back(manual);
  for (const SpaceSpec& s : specs) {
    const SpaceSpec parsed = ParseSpaceSpec(s.ToString());
    const SpaceSpec canon = s.Canonical();
    EXPECT_EQ(canon, parsed) << s.ToString();
    EXPECT_EQ(canon.ToString(), s.ToString());
    EXPECT_EQ(canon.Canonical(), canon) << "idempotent: " << s.ToString();
  }
}

}  // namespace
}  // namespace obspace
