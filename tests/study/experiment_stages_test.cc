// Experiment files with searches, search spaces, figure panels and probes:
// parsing, --scale, errors, and the trials of "search:<name>" spaces.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "obspace/study/experiment.h"

namespace obspace {
namespace {

const char* kBase = R"(
tasks: [inverted_double_pendulum, hopper]
searches:
  main: {steps: {inverted_double_pendulum: 30000, default: 200000}, metric: all}
  half: {steps: 50000, metric: half, grouping: random, prune: false, dropout: 0.0}
spaces: [rs, "search:main", "search:half"]
figures:
  - {title: "(a) metric", spaces: ["search:main", "search:half"]}
seeds: 2
steps: 100000
sac_preset: paper
)";

std::string ErrorOf(const std::string& yaml, double scale = 1.0) {
  try {
    ParseExperiment(yaml, "t", scale);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ExperimentStagesTest, SearchesExpandIntoJobsPerVariantTaskAndSeed) {
  const Experiment e = ParseExperiment(kBase, "t");
  ASSERT_EQ(e.searches.size(), 2u);
  EXPECT_EQ(e.searches[0].name, "main");  // in file order
  ASSERT_EQ(e.search_jobs.size(), 2u * 2u * 2u);
  std::set<std::string> dirs;
  for (const SearchJob& j : e.search_jobs) {
    dirs.insert(j.dir);
    const SearchVariant& v = e.searches.at(j.variant);
    EXPECT_EQ(j.base.total_steps, v.steps.at(j.task));
    EXPECT_EQ(j.base.space.ToString(), "rs");
    EXPECT_EQ(j.base.seed, j.seed);
    EXPECT_LE(j.base.sac.learning_starts, j.base.total_steps);
  }
  EXPECT_EQ(dirs.size(), e.search_jobs.size());
  // Grid: rs is concrete, the two search spaces wait for their searches.
  EXPECT_EQ(e.trials.size(), 2u * 2u);
  EXPECT_EQ(e.pending.size(), 2u * 2u * 2u);
  for (const PendingTrial& p : e.pending) {
    const SearchJob& j = e.search_jobs.at(p.job);
    EXPECT_EQ(j.task, p.proto.config.task);
    EXPECT_EQ(j.seed, p.proto.config.seed);
    EXPECT_EQ("search:" + e.searches.at(j.variant).name, p.proto.label);
    EXPECT_EQ(p.proto.config.total_steps, 100000);
  }
  ASSERT_EQ(e.figures.size(), 1u);
  EXPECT_EQ(e.figures[0].spaces, (std::vector<std::string>{"search:main", "search:half"}));
}

TEST(ExperimentStagesTest, PerTaskStepsAndVariantSettings) {
  const Experiment e = ParseExperiment(kBase, "t");
  for (const SearchVariant& v : e.searches) {
    if (v.name == "main") {
      EXPECT_EQ(v.steps.at("inverted_double_pendulum"), 30000);
      EXPECT_EQ(v.steps.at("hopper"), 200000);
      EXPECT_EQ(v.metric, "all");
      EXPECT_TRUE(v.prune);
      EXPECT_DOUBLE_EQ(v.dropout, 0.1);
    } else {
      EXPECT_EQ(v.steps.at("hopper"), 50000);
      EXPECT_EQ(v.grouping, "random");
      EXPECT_FALSE(v.prune);
      EXPECT_DOUBLE_EQ(v.dropout, 0.0);
    }
  }
}

TEST(ExperimentStagesTest, ScaleShortensSearchesAndProbes) {
  std::string y = kBase;
  y += "probes:\n  - {task: hopper, space: ours+x, dropout: [0.1, 0.01], steps: 200000}\n";
  const Experiment e = ParseExperiment(y, "t", 0.1);
  for (const SearchVariant& v : e.searches) {
    if (v.name == "main") {
      EXPECT_EQ(v.steps.at("inverted_double_pendulum"), 3000);
    }
  }
  for (const SearchJob& j : e.search_jobs) EXPECT_EQ(j.base.total_steps, e.searches[j.variant].steps.at(j.task));
  ASSERT_EQ(e.probes.size(), 1u);
  EXPECT_EQ(e.probes[0].base.total_steps, 20000);
  EXPECT_EQ(e.probes[0].dropouts, (std::vector<double>{0.1, 0.01}));
}

TEST(ExperimentStagesTest, ResolvedSearchTrialsKeepTheirLabelAndGetDistinctIds) {
  Experiment e = ParseExperiment(kBase, "t");
  std::vector<SpaceSpec> selected(e.search_jobs.size(), ParseSpaceSpec("rs"));  // every search kept RS
  ResolvePendingTrials(e, selected);
  EXPECT_TRUE(e.pending.empty());
  ASSERT_EQ(e.trials.size(), 4u + 8u);
  std::set<std::string> ids;
  for (const Trial& t : e.trials) {
    EXPECT_TRUE(ids.insert(t.id).second) << "duplicate id " << t.id;
    EXPECT_EQ(t.config.space.ToString(), "rs");
  }
  EXPECT_EQ(e.trials.back().label.rfind("search:", 0), 0u);
  // Same selection, same ids (a resumed run finds its trials).
  Experiment again = ParseExperiment(kBase, "t");
  ResolvePendingTrials(again, selected);
  for (size_t i = 0; i < e.trials.size(); ++i) EXPECT_EQ(e.trials[i].id, again.trials[i].id);
}

TEST(ExperimentStagesTest, BadSearchInputNamesTheValue) {
  const std::string head = "tasks: [hopper]\n";
  EXPECT_NE(ErrorOf(head + "spaces: [\"search:nope\"]\n").find("names no search"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "searches: {a: {stepz: 5}}\nspaces: [rs]\n").find("unknown key 'searches.a.stepz'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head + "searches: {a: {metric: best}}\nspaces: [rs]\n").find("best"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "searches: {a: {grouping: odd}}\nspaces: [rs]\n").find("semantic or random"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head + "searches: {a: {dropout: 1.5}}\nspaces: [rs]\n").find("dropout=1.5"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "searches: {a: {steps: -3}}\nspaces: [rs]\n").find("-3"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "searches: {a: {seeds: [5]}}\nspaces: [\"search:a\"]\nseeds: 2\n").find("no run for seed 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head + "spaces: [rs]\nfigures: [{title: x, spaces: [oai]}]\n").find("not in 'spaces'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head + "probes: [{task: hopper, space: rs, dropout: [1.0]}]\n").find("probes 'hopper rs': dropout=1.0 must be rates in [0, 1)"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head + "probes: [{task: hopper, space: rs, color: red}]\n").find("probes.color"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head).find("'spaces' must be a non-empty list"), std::string::npos);
}

// report_at: steps of the report's returns table, scaled like steps, sorted,
// without repeats; it is no training setting (the trials' ids stay).
TEST(ExperimentStagesTest, ReportAtListsStepsAndLeavesTrialsAlone) {
  const std::string head = "tasks: [hopper]\nspaces: [rs]\nsteps: 200000\n";
  const Experiment plain = ParseExperiment(head, "t");
  EXPECT_TRUE(plain.report_at.empty());
  const Experiment e = ParseExperiment(head + "report_at: [2e5, 100000, 100000]\n", "t");
  EXPECT_EQ(e.report_at, (std::vector<int64_t>{100000, 200000}));
  ASSERT_EQ(e.trials.size(), plain.trials.size());
  for (size_t i = 0; i < e.trials.size(); ++i) EXPECT_EQ(e.trials[i].id, plain.trials[i].id);
  EXPECT_EQ(ParseExperiment(head + "report_at: [100000]\n", "t", 0.1).report_at, (std::vector<int64_t>{10000}));
  EXPECT_NE(ErrorOf(head + "report_at: 100000\n").find("'report_at' must be a non-empty list"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "report_at: []\n").find("'report_at' must be a non-empty list"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "report_at: [1e5, ten]\n").find("report_at='ten' must be a whole step count >= 1"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "report_at: [0]\n").find("report_at='0' must be a whole step count >= 1"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "report_at: [-5]\n").find("report_at='-5' must be a whole step count >= 1"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "report_at: [1.5]\n").find("report_at='1.5' must be a whole step count >= 1"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "report_at: [[5]]\n").find("'report_at' must be a non-empty list"), std::string::npos);
}

// reference: a published curve per task for the report's figures; no
// training setting (the trials' ids stay); bad lists are named.
TEST(ExperimentStagesTest, ReferenceCurvesParseAndLeaveTrialsAlone) {
  const std::string head = "tasks: [Hopper-v4, walker2d]\nspaces: [rs]\nsteps: 200000\n";
  const Experiment plain = ParseExperiment(head, "t");
  EXPECT_TRUE(plain.references.empty());
  const Experiment e = ParseExperiment(
      head + "reference: {hopper: {label: \"Pub SAC\", source: somewhere, steps: [0, 5000], mean: [1.5, 20], sd: [0, 3]}}\n", "t");
  ASSERT_EQ(e.references.size(), 1u);
  EXPECT_EQ(e.references[0].task, plain.trials[0].config.task);
  EXPECT_EQ(e.references[0].label, "Pub SAC");
  EXPECT_EQ(e.references[0].source, "somewhere");
  EXPECT_EQ(e.references[0].steps, (std::vector<int64_t>{0, 5000}));
  EXPECT_EQ(e.references[0].mean, (std::vector<double>{1.5, 20}));
  EXPECT_EQ(e.references[0].sd, (std::vector<double>{0, 3}));
  ASSERT_EQ(e.trials.size(), plain.trials.size());
  for (size_t i = 0; i < e.trials.size(); ++i) EXPECT_EQ(e.trials[i].id, plain.trials[i].id);
  auto ref = [&](const std::string& body) { return ErrorOf(head + "reference: {" + body + "}\n"); };
  const std::string ok = "label: x, steps: [0, 10], mean: [1, 2], sd: [0, 1]";
  EXPECT_NE(ref("half_cheetah: {" + ok + "}").find("reference 'half_cheetah' is not one of the experiment's tasks"),
            std::string::npos);
  EXPECT_NE(ref("hopper: {label: x, steps: [0, 10], mean: [1], sd: [0, 1]}").find("the same length (2, 1, 2)"),
            std::string::npos);
  EXPECT_NE(ref("hopper: {label: x, steps: [10, 0], mean: [1, 2], sd: [0, 1]}").find("ascending order ('0' is not)"),
            std::string::npos);
  EXPECT_NE(ref("hopper: {label: x, steps: [0, 10], mean: [1, 2], sd: [0, -1]}").find("sd '-1' is negative"),
            std::string::npos);
  EXPECT_NE(ref("hopper: {label: x, steps: [0, 10], mean: [1, nan], sd: [0, 1]}").find("'nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(ref("hopper: {label: x, steps: [0, 1e30], mean: [1, 2], sd: [0, 1]}").find("from 0 to 1e15"),
            std::string::npos);
  EXPECT_NE(ref("hopper: {label: x, steps: [0, [10]], mean: [1, 2], sd: [0, 1]}").find("not of lists or maps"),
            std::string::npos);
  EXPECT_NE(ref("no_such_task: {" + ok + "}").find("reference 'no_such_task': "), std::string::npos);
  // One number per item: an item's own comma, or an empty item, is refused.
  EXPECT_NE(ref("hopper: {label: x, steps: [0, 10], mean: ['1,2'], sd: [0, 1]}").find("reference.mean: '1,2' is not a finite number"),
            std::string::npos);
  EXPECT_NE(ref("hopper: {label: x, steps: ['', 10], mean: [1, 2], sd: [0, 1]}").find("reference.steps: '' is not a finite number"),
            std::string::npos);
  EXPECT_NE(ref("hopper: {" + ok + ", colour: red}").find("unknown key 'reference.colour'"), std::string::npos);
  EXPECT_NE(ref("hopper: {steps: [0, 10], mean: [1, 2], sd: [0, 1]}").find("a label is missing"), std::string::npos);
  EXPECT_NE(ref("hopper: {" + ok + "}, Hopper-v4: {" + ok + "}").find("is given twice"), std::string::npos);
}

// critic_spaces crosses the grid; "same" keeps the ids of the symmetric
// trials (so a file that adds the axis continues its committed store), the
// asymmetric trials get their own ids and a label naming the critic; a
// search can fix the critic for every candidate.
TEST(ExperimentStagesTest, CriticSpacesCrossTheGridAndKeepTheSymmetricIds) {
  const std::string plain = "tasks: [hopper]\nspaces: [rs, \"rs@realistic\"]\nseeds: 2\nsteps: 1000\n";
  const Experiment a = ParseExperiment(plain, "t");
  const Experiment b = ParseExperiment(plain + "critic_spaces: [same, \"q,q_dot,contact\"]\n"
                                       "figures: [{title: x, spaces: [\"rs (critic gc,contact)\", rs]}]\n", "t");
  ASSERT_EQ(a.trials.size(), 4u);
  ASSERT_EQ(b.trials.size(), 8u);
  // Space-major, then critic, then seed.
  EXPECT_EQ(b.trials[0].id, a.trials[0].id);
  EXPECT_EQ(b.trials[1].id, a.trials[1].id);
  EXPECT_EQ(b.trials[4].id, a.trials[2].id);
  EXPECT_FALSE(b.trials[0].config.critic_space.has_value());
  ASSERT_TRUE(b.trials[2].config.critic_space.has_value());
  EXPECT_EQ(b.trials[2].config.critic_space->ToString(), "gc,contact");
  EXPECT_EQ(b.trials[2].SpaceLabel(), "rs (critic gc,contact)");
  EXPECT_EQ(b.trials[6].SpaceLabel(), "rs@realistic (critic gc,contact)");
  EXPECT_NE(b.trials[2].config_yaml.find("critic_space: gc,contact"), std::string::npos) << b.trials[2].config_yaml;
  std::set<std::string> ids;
  for (const Trial& t : b.trials) EXPECT_TRUE(ids.insert(t.id).second);
  // A search with a fixed privileged critic.
  const Experiment s = ParseExperiment(
      "tasks: [hopper]\nsearches: {priv: {steps: 1000, critic_space: gc}}\nspaces: [\"search:priv\"]\n", "t");
  ASSERT_EQ(s.search_jobs.size(), 1u);
  ASSERT_TRUE(s.search_jobs[0].base.critic_space.has_value());
  EXPECT_EQ(s.search_jobs[0].base.critic_space->ToString(), "gc");
  EXPECT_EQ(s.search_jobs[0].base.space.ToString(), "rs");
  // Its selected space trains with the critic it was chosen under.
  ASSERT_EQ(s.pending.size(), 1u);
  ASSERT_TRUE(s.pending[0].proto.config.critic_space.has_value());
  EXPECT_EQ(s.pending[0].proto.config.critic_space->ToString(), "gc");
  // Bad input: one line naming the value and what would be valid.
  const std::string bad = ErrorOf(plain + "critic_spaces: [same, \"q,warp\"]\n");
  EXPECT_NE(bad.find("critic_spaces"), std::string::npos) << bad;
  EXPECT_NE(bad.find("warp"), std::string::npos) << bad;
  EXPECT_NE(bad.find("same"), std::string::npos) << bad;
  EXPECT_EQ(bad.find('\n'), std::string::npos) << bad;
  EXPECT_NE(ErrorOf(plain + "critic_spaces: []\n").find("non-empty list"), std::string::npos);
  EXPECT_NE(ErrorOf(plain + "critic_spaces: [gc]\nset: {critic_space: gc}\n").find("not both"), std::string::npos);
}

TEST(ExperimentStagesTest, CustomGroupsReplaceTheSemanticOnes) {
  const Experiment e = ParseExperiment(
      "tasks: [hopper]\nsearches: {c: {steps: 100, groups: {vel: [c1_dot, z], feet: contact}}}\nspaces: [rs]\n", "t");
  ASSERT_EQ(e.searches.size(), 1u);
  const SearchVariant& v = e.searches[0];
  EXPECT_EQ(v.grouping, "custom");
  ASSERT_EQ(v.groups.size(), 2u);
  EXPECT_EQ(v.groups[0].first, "vel");
  EXPECT_EQ(v.groups[0].second, (std::vector<std::string>{"c1_dot", "z"}));
  EXPECT_EQ(v.groups[1].second, (std::vector<std::string>{"contact"}));
  EXPECT_NE(ErrorOf("tasks: [hopper]\nsearches: {c: {groups: {v: [nochan]}}}\nspaces: [rs]\n").find("'nochan'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("tasks: [hopper]\nsearches: {c: {grouping: random, groups: {v: [z]}}}\nspaces: [rs]\n")
                .find("grouping: custom"),
            std::string::npos);
}

TEST(ExperimentStagesTest, ShippedPaperFilesParse) {
  for (const char* f : {"fig1", "fig2a", "fig2b", "fig3", "fig4", "fig5"}) {
    const std::string path = std::string(OBSPACE_SOURCE_DIR) + "/experiments/paper/" + f + ".yaml";
    EXPECT_NO_THROW(LoadExperiment(path, 0.05)) << path;
  }
  const Experiment fig5 = LoadExperiment(std::string(OBSPACE_SOURCE_DIR) + "/experiments/paper/fig5.yaml");
  EXPECT_EQ(fig5.figures.size(), 4u);
  EXPECT_EQ(fig5.search_jobs.size(), 7u * 10u);
}

}  // namespace
}  // namespace obspace

namespace obspace {
namespace {

TEST(ExperimentStagesTest, TrialIdsStayThoseOfEarlierVersions) {
  // Committed results (results/) are found again by id: these ids were
  // printed by `obspace run experiments/quick.yaml --dry-run` at commit
  // 4bfff83, before sac.ent_coef existed. A config key added since must not
  // change them. A folder made before oneDNN became the default kernel
  // (2026-12-19) reads its file with sac.gemm openblas and keeps them; the
  // same file in a new folder trains on oneDNN, under ids of its own.
  const std::string text = R"(
tasks: [inverted_double_pendulum]
spaces: [rs, gc, oai, ours]
seeds: 3
steps: 10000
sac_preset: paper
eval_freq: 1000
eval_episodes: 5
test_episodes: 5
log_interval: 1000
checkpoint_freq: 5000
)";
  const Experiment e = ParseExperiment(text, "quick", 1.0, "openblas");
  ASSERT_EQ(e.trials.size(), 12u);
  EXPECT_EQ(e.trials[0].id, "2f0aadaaea919dac");
  EXPECT_EQ(e.trials[1].id, "5874c965bdc33ba1");
  EXPECT_EQ(e.trials[3].id, "a958c2bc97029e3f");
  EXPECT_EQ(e.trials[0].config.sac.gemm, "openblas");
  const Experiment now = ParseExperiment(text, "quick", 1.0);
  EXPECT_EQ(now.trials[0].config.sac.gemm, "onednn");
  EXPECT_NE(now.trials[0].id, e.trials[0].id);
  // The file's own setting wins over the folder's.
  const Experiment pinned = ParseExperiment(text + "set: {sac.gemm: openblas}\n", "quick", 1.0);
  EXPECT_EQ(pinned.trials[0].id, "2f0aadaaea919dac");
}

}  // namespace
}  // namespace obspace
