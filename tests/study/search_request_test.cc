// `obspace search`'s experiment as values (SearchExperiment) is the
// experiment its folder record (SearchRecordYaml, search.yaml) reads back
// to: the same variant, jobs, configs and ids, for each kind of request.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "obspace/env/space_on_task.h"
#include "obspace/rl/config.h"
#include "obspace/study/experiment.h"
#include "obspace/study/search_settings.h"

namespace obspace {
namespace {

void ExpectSame(const Experiment& a, const Experiment& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.source_yaml, b.source_yaml);
  EXPECT_TRUE(a.trials.empty() && b.trials.empty() && a.pending.empty() && b.pending.empty());
  ASSERT_EQ(a.searches.size(), 1u);
  ASSERT_EQ(b.searches.size(), 1u);
  const SearchVariant& va = a.searches[0];
  const SearchVariant& vb = b.searches[0];
  EXPECT_EQ(va.name, vb.name);
  for (const SearchSetting& st : SearchSettings())
    if (st.get) EXPECT_EQ(st.get(va), st.get(vb)) << st.key;
  EXPECT_EQ(va.start.ToString(), vb.start.ToString());
  EXPECT_EQ(va.groups, vb.groups);
  EXPECT_EQ(va.steps, vb.steps);
  EXPECT_EQ(va.seeds, vb.seeds);
  EXPECT_EQ(va.critic_space.has_value(), vb.critic_space.has_value());
  ASSERT_EQ(a.search_jobs.size(), b.search_jobs.size());
  for (size_t i = 0; i < a.search_jobs.size(); ++i) {
    const SearchJob& ja = a.search_jobs[i];
    const SearchJob& jb = b.search_jobs[i];
    EXPECT_EQ(ja.task, jb.task);
    EXPECT_EQ(ja.seed, jb.seed);
    EXPECT_EQ(ja.dir, jb.dir);
    EXPECT_EQ(ToYaml(ja.base), ToYaml(jb.base));
    EXPECT_EQ(IdentityText(ja.base), IdentityText(jb.base));
  }
}

void ExpectRoundTrip(const SearchRequest& r) {
  const Experiment built = SearchExperiment(r);
  const Experiment read = ParseExperiment(SearchRecordYaml(r), "search");
  ExpectSame(built, read);
}

TEST(SearchRequest, ValuesAndTheirRecordAreTheSameExperiment) {
  SearchRequest r;
  r.task = "InvertedDoublePendulum-v4";
  r.steps = "3000";
  ExpectRoundTrip(r);

  r.seeds = {0, 1, 2};
  r.sac_preset = "paper";
  r.set = {{"sac.learning_rate", "1e-3"}, {"sac.hidden", "[64, 64]"}, {"sac.gemm", "openblas"}};
  r.settings = {{"metric", "all"}, {"grouping", "random"}, {"race", "default"}, {"dropout", "0.2"},
                {"prune", "false"}, {"probe_steps", "1e3"}};
  ExpectRoundTrip(r);

  SearchRequest h;
  h.task = "hopper";
  h.steps = "2e4";
  h.start = ParseSpaceOnTask("ours@h2", "hopper");
  h.groups = {{"vel", {"c1_dot", "z"}}, {"feet", {"contact"}}};
  h.set = {{"critic_space", "gc"}};
  h.settings = {{"method", "masked"}, {"mask_rate", "0.3"}};
  ExpectRoundTrip(h);

  SearchRequest f;  // a shipped task file, a fast search
  f.task = "ant";
  f.steps = "2000";
  f.settings = {{"race", "0.5:0.1"}, {"hardware_only", "false"}};
  ExpectRoundTrip(f);
}

TEST(SearchRequest, AKeyGivenTwiceOrAGridKeyInSetIsRefused) {
  SearchRequest r;
  r.task = "inverted_double_pendulum";
  r.set = {{"sac.tau", "0.01"}, {"sac.tau", "0.02"}};
  EXPECT_THROW(
      {
        try {
          SearchExperiment(r);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("set.sac.tau is given twice"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  r.set = {{"seed", "3"}};
  EXPECT_THROW(SearchExperiment(r), std::invalid_argument);
  r.set.clear();
  r.groups = {{"vel", {"no_such_channel"}}};
  EXPECT_THROW(SearchExperiment(r), std::invalid_argument);
}

}  // namespace
}  // namespace obspace
