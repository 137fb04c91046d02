// One run, many trial ids (study/same_runs.h): a trial takes the record of a
// done trial that trains the same run, never one that trains another run, was
// trained with other BLAS kernels, or that a race limit changes; two searches
// that propose the same candidate (the paper's and the fast mode's) train it
// once.
#include "obspace/study/same_runs.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "obspace/study/executor.h"
#include "obspace/study/experiment.h"
#include "obspace/rl/gemm.h"
#include "obspace/study/search_journal.h"
#include "obspace/study/search_stage.h"
#include "obspace/study/store.h"
#include "obspace/util/files.h"
#include "obspace/util/provenance.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

// A store file and what SQLite keeps beside it in WAL mode.
void RemoveStore(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix);
}

std::string TempStore(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("obspace-same-" + name + "-" + std::to_string(getpid()) + ".sqlite");
  RemoveStore(p.string());
  return p.string();
}

TrainConfig Config(const std::string& space, uint64_t seed) {
  TrainConfig c = ResolveTrainConfig({{"task", "inverted_double_pendulum"}, {"sac_preset", "paper"}});
  c.space = ParseSpaceSpec(space);
  c.seed = seed;
  c.total_steps = 1000;
  return c;
}

// Episodes with return 10 * i at step 100 * i: running All 10 at 100, 55 at 1000.
std::vector<EpisodeRecord> Rising() {
  std::vector<EpisodeRecord> e;
  for (int i = 1; i <= 10; ++i) e.push_back(EpisodeRecord{100 * i, 10.0 * i, 100, false});
  return e;
}

// Registers `cfg` as trial `id` and completes it with Rising() under `provenance`.
void Done(ResultStore& s, const std::string& id, const TrainConfig& cfg, const std::string& provenance) {
  s.AddTrials({TrialSpec{id, "e", cfg.task, cfg.space.ToString(), cfg.seed, cfg.total_steps, ToYaml(cfg)}});
  EvalResult ev;
  ev.step = 1000;
  ev.returns = {1.0, 2.0};
  ev.mean = 1.5;
  ev.std = 0.5;
  s.CompleteTrial(id, Rising(), {ev}, Scores{55.0, 80.0, 1.5, 10}, 12.5, provenance);
}

void Queue(ResultStore& s, const std::string& id, const TrainConfig& cfg) {
  s.AddTrials({TrialSpec{id, "e", cfg.task, cfg.space.ToString(), cfg.seed, cfg.total_steps, ToYaml(cfg)}});
}

// The provenance line of a run of this program with the default engine
// (oneDNN fp32): the program's line, then its GEMM kernel.
const std::string kHere = ProvenanceLine(CurrentProvenance()) + "; " + GemmProvenance("fused", "onednn", "fp32");

TEST(SameRunsTest, RunKeyIgnoresOnlyWhatChangesNoNumber) {
  const TrainConfig a = Config("rs", 0);
  TrainConfig b = a;
  b.checkpoint_freq = 12345;
  b.log_interval = 7;
  b.stop_below = {{500, 3.0}};
  EXPECT_EQ(RunKey(a), RunKey(b));
  for (auto change : std::vector<void (*)(TrainConfig&)>{
           [](TrainConfig& c) { c.seed = 1; }, [](TrainConfig& c) { c.total_steps = 2000; },
           [](TrainConfig& c) { c.eval_freq = 300; }, [](TrainConfig& c) { c.sac.learning_rate = 1e-3; },
           [](TrainConfig& c) { c.space = ParseSpaceSpec("oai"); }}) {
    TrainConfig c = a;
    change(c);
    EXPECT_NE(RunKey(a), RunKey(c)) << IdentityText(c);
  }
}

TEST(SameRunsTest, StopsEarlyIsTheLearnersRule) {
  TrainConfig c = Config("rs", 0);
  EXPECT_FALSE(StopsEarly(c, Rising()));
  c.stop_below = {{500, 20.0}};  // running All at 500: 30
  EXPECT_FALSE(StopsEarly(c, Rising()));
  c.stop_below = {{500, 31.0}};
  EXPECT_TRUE(StopsEarly(c, Rising()));
  c.stop_below = {{50, 1e9}};  // no episode by step 50: NaN never stops
  EXPECT_FALSE(StopsEarly(c, Rising()));
  c.stop_below = {{1000, 1e9}};  // a check at the last step ends the run where it ends anyway
  EXPECT_FALSE(StopsEarly(c, Rising()));
}

TEST(SameRunsTest, TakesTheRecordOfTheSameRunOnly) {
  const std::string path = TempStore("take");
  auto s = ResultStore::Open(path);
  s->PutExperiment("e", "");
  const TrainConfig base = Config("rs", 0);
  Done(*s, "src", base, kHere);

  TrainConfig raced = base;  // the fast mode's twin: its limit does not stop the record
  raced.stop_below = {{500, 20.0}};
  raced.checkpoint_freq = 0;
  Queue(*s, "twin", raced);
  ASSERT_EQ(TakeSameRun(*s, "twin", raced), std::optional<std::string>("src"));
  EXPECT_EQ(s->Trial("twin")->status, TrialStatus::kDone);
  EXPECT_EQ(s->TrialScores("twin")->all, 55.0);
  EXPECT_EQ(s->Episodes("twin").size(), 10u);
  EXPECT_EQ(s->Evaluations("twin").size(), 1u);
  EXPECT_EQ(s->Trial("twin")->wall_seconds, 12.5);
  EXPECT_EQ(s->Trial("twin")->provenance, "same run as trial src; " + kHere);
  EXPECT_EQ(ProvenanceBlas(s->Trial("twin")->provenance), ProvenanceBlas(kHere));

  // A copy of the copy names the trial that trained it.
  TrainConfig third = base;
  third.log_interval = 250;
  Queue(*s, "third", third);
  ASSERT_TRUE(TakeSameRun(*s, "third", third));
  EXPECT_EQ(s->Trial("third")->provenance, "same run as trial src; " + kHere);

  // A limit the record falls below: the raced run would have stopped.
  TrainConfig stopped = base;
  stopped.stop_below = {{500, 31.0}};
  Queue(*s, "stopped", stopped);
  EXPECT_FALSE(TakeSameRun(*s, "stopped", stopped));
  EXPECT_EQ(s->Trial("stopped")->status, TrialStatus::kQueued);

  // Another run: other seed, other learning rate.
  TrainConfig other = base;
  other.sac.learning_rate = 1e-3;
  Queue(*s, "other", other);
  EXPECT_FALSE(TakeSameRun(*s, "other", other));
  TrainConfig seed1 = base;
  seed1.seed = 1;
  Queue(*s, "seed1", seed1);
  EXPECT_FALSE(TakeSameRun(*s, "seed1", seed1));
  s.reset();  // closed first, so SQLite leaves no -wal or -shm beside it
  RemoveStore(path);
}

// Also a run resumed under a build of other kernels; one resumed under another
// commit with the same kernels is the same run.
TEST(SameRunsTest, NeverTakesARecordOfOtherKernelsOrAStoppedOne) {
  const std::string path = TempStore("kernels");
  auto s = ResultStore::Open(path);
  s->PutExperiment("e", "");
  const TrainConfig base = Config("rs", 0);
  Done(*s, "old", base, "obspace 0.1.0 (abc); MuJoCo 2.2.2; OpenBLAS 0.3.21 DYNAMIC_ARCH Cooperlake");
  Done(*s, "unrecorded", base, "");
  TrainConfig fast = base;  // a raced record that did stop (its own limit, at 500)
  fast.stop_below = {{500, 31.0}};
  Done(*s, "raced", fast, kHere);
  // Resumed from a checkpoint of a build with other kernels: mixed numbers.
  const std::string cooper_line = "obspace 0.1.0 (abc); MuJoCo 2.2.2; OpenBLAS 0.3.21 DYNAMIC_ARCH Cooperlake";
  Done(*s, "resumed_mixed", base, kHere + " | steps 0-300: " + cooper_line);
  Queue(*s, "want", base);
  EXPECT_FALSE(SameRunDone(*s, "want", base));
  EXPECT_FALSE(TakeSameRun(*s, "want", base));
  EXPECT_EQ(s->Trial("want")->status, TrialStatus::kQueued);
  // Resumed under another commit with this process's kernels: the same numbers.
  const size_t open = kHere.find(" ("), close = kHere.find(")");
  const std::string other_commit = kHere.substr(0, open) + " (0123abc" + kHere.substr(close);
  Done(*s, "resumed_same", base, kHere + " | steps 0-300: " + other_commit);
  EXPECT_EQ(TakeSameRun(*s, "want", base), std::optional<std::string>("resumed_same"));
  s.reset();  // closed first, so SQLite leaves no -wal or -shm beside it
  RemoveStore(path);
}

TEST(SameRunsTest, TheKeyAsRegisteredAndTheWholeNumericsDecide) {
  const std::string path = TempStore("registered");
  auto s = ResultStore::Open(path);
  s->PutExperiment("e", "");
  const TrainConfig base = Config("rs", 0);
  // Registered under another key (a task file edited since, say): its config
  // alone would match, the key it was registered with does not.
  s->AddTrials({TrialSpec{"stale", "e", base.task, "rs", 0, base.total_steps, ToYaml(base), "0123456789abcdef"}});
  s->CompleteTrial("stale", Rising(), {}, Scores{55.0, 80.0, 1.5, 10}, 1.0, kHere);
  EXPECT_EQ(s->StoredRunKey("stale"), "0123456789abcdef");
  // Same BLAS, other MuJoCo; and a provenance of unknown kernels.
  const std::string mujoco = kHere.substr(kHere.find("; MuJoCo ") + 9, kHere.find("; ", kHere.find("; MuJoCo ") + 2) -
                                                                          kHere.find("; MuJoCo ") - 9);
  std::string other_mujoco = kHere;
  other_mujoco.replace(kHere.find("; MuJoCo ") + 9, mujoco.size(), "9.9.9");
  Done(*s, "mujoco", base, other_mujoco);
  Done(*s, "unknown", base, "obspace 0.1.0 (abc); MuJoCo " + mujoco + "; unknown");
  Queue(*s, "want", base);
  EXPECT_FALSE(SameRunDone(*s, "want", base));
  // Registered with its own key: taken.
  s->AddTrials({TrialSpec{"keyed", "e", base.task, "rs", 0, base.total_steps, ToYaml(base), TrialId(RunKey(base))}});
  s->CompleteTrial("keyed", Rising(), {}, Scores{55.0, 80.0, 1.5, 10}, 1.0, kHere);
  EXPECT_EQ(SameRunDone(*s, "want", base), std::optional<std::string>("keyed"));
  s.reset();  // closed first, so SQLite leaves no -wal or -shm beside it
  RemoveStore(path);
}

TEST(SameRunsTest, FollowersOfAFailedRunTrainOneAtATime) {
  const std::string path = TempStore("followers");
  auto s = ResultStore::Open(path);
  s->PutExperiment("e", "");
  std::vector<Trial> t(4);
  for (size_t i = 0; i < t.size(); ++i) {
    t[i].id = "t" + std::to_string(i);
    t[i].config = Config("rs", 0);
    t[i].label = "label" + std::to_string(i);
    Queue(*s, t[i].id, t[i].config);
  }
  SameRunFollowers followers;
  followers["t0"] = {&t[1], &t[2], &t[3]};
  RunSummary sum;
  std::vector<std::string> lines;
  const auto print = [&](const std::string& l) { lines.push_back(l); };
  s->MarkFailed("t0", "boom");
  // t0 failed: t1 trains, t2 and t3 wait for it.
  std::vector<const Trial*> next = SettleFollowers(*s, "", "t0", followers, sum, print);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0]->id, "t1");
  ASSERT_EQ(followers.count("t1"), 1u);
  EXPECT_EQ(followers["t1"].size(), 2u);
  // t1 done: both take its record.
  s->CompleteTrial("t1", Rising(), {}, Scores{55.0, 80.0, 1.5, 10}, 1.0, kHere);
  EXPECT_TRUE(SettleFollowers(*s, "", "t1", followers, sum, print).empty());
  EXPECT_EQ(sum.same_run, 2);
  EXPECT_EQ(s->Trial("t3")->status, TrialStatus::kDone);
  EXPECT_EQ(lines.size(), 2u);
  EXPECT_TRUE(followers.empty());
  // Followers left when a run ends (an outcome lost) are failed, with why.
  followers["t1"] = {&t[0]};
  EXPECT_EQ(FailFollowers(*s, followers, sum), 1);
  EXPECT_EQ(s->Trial("t0")->status, TrialStatus::kFailed);
  EXPECT_NE(s->Trial("t0")->message.find("t1"), std::string::npos);
  s.reset();  // closed first, so SQLite leaves no -wal or -shm beside it
  RemoveStore(path);
}

// Scripted candidates that count each run (RunKey) they train; returns grow
// with the space's text, so the fast mode's twins are never stopped.
class RunCountingExecutor final : public StageExecutor {
 public:
  explicit RunCountingExecutor(int slots = 2) : slots_(slots) {}
  int slots() const override { return slots_; }
  TrialOutcome RunCandidate(const Trial& t) override {
    {
      std::lock_guard lock(mu_);
      ++runs_[RunKey(t.config)];
      checkpoint_freq_[t.id] = t.config.checkpoint_freq;
    }
    const double level = 100.0 * static_cast<double>(t.config.space.ToString().size());
    TrialOutcome o;
    o.id = t.id;
    o.ok = true;
    double sum = 0.0;
    for (int i = 1; i <= 10; ++i) {
      o.episodes.push_back(EpisodeRecord{t.config.total_steps * i / 10, level * i / 10.0, 10, true});
      sum += level * i / 10.0;
    }
    o.scores.all = o.scores.half = o.scores.test = sum / 10.0;
    o.scores.episodes = 10;
    o.provenance = kHere;
    return o;
  }
  std::string RunProbe(const std::string&) override { return "no probes in this test"; }
  std::map<std::string, int> runs() {
    std::lock_guard lock(mu_);
    return runs_;
  }
  std::map<std::string, int64_t> checkpoint_freq() {
    std::lock_guard lock(mu_);
    return checkpoint_freq_;
  }

 private:
  int slots_;
  std::mutex mu_;
  std::map<std::string, int> runs_;
  std::map<std::string, int64_t> checkpoint_freq_;  // per trial id trained
};

TEST(SameRunsTest, PaperAndFastModeTrainEachCandidateOnce) {
  const std::string dir = (fs::temp_directory_path() / ("obspace-same-pf-" + std::to_string(getpid()))).string();
  fs::remove_all(dir);
  const Experiment exp = ParseExperiment(R"(
tasks: [inverted_double_pendulum]
searches:
  paper: {steps: 1000, prune: false}
  fast: {steps: 1000, prune: false, race: default}
seeds: 2
sac_preset: paper
)",
                                         "same-pf");
  RunOptions opt;
  opt.exp_dir = dir;
  opt.jobs = 2;
  opt.quiet = true;
  RunCountingExecutor exec;
  const SearchStageSummary sum = RunSearchStage(exp, opt, &exec);
  ASSERT_EQ(sum.completed, 4);
  for (const SearchJobResult& r : sum.results) ASSERT_TRUE(r.ok) << r.message;
  const std::map<std::string, int> runs = exec.runs();
  ASSERT_FALSE(runs.empty());
  for (const auto& [key, n] : runs) EXPECT_EQ(n, 1) << "trained " << n << " times:\n" << key;
  // Both modes decided alike (nothing was stopped); the raced twins took the
  // paper's records or gave theirs, and say so.
  EXPECT_EQ(sum.results[0].selected_space.ToString(), sum.results[2].selected_space.ToString());
  EXPECT_EQ(sum.results[1].selected_space.ToString(), sum.results[3].selected_space.ToString());
  auto store = ResultStore::Open(dir + "/store.sqlite", ResultStore::Mode::kExisting);
  int taken = 0;
  for (const TrialRow& row : store->Trials("same-pf.search")) {
    if (row.provenance.rfind("same run as trial ", 0) != 0) continue;
    ++taken;
    const std::string from = row.provenance.substr(18, 16);
    EXPECT_EQ(RunKey(FromYaml(row.spec.config_yaml)), RunKey(FromYaml(store->Trial(from)->spec.config_yaml)));
    EXPECT_EQ(store->TrialScores(row.spec.id)->all, store->TrialScores(from)->all);
  }
  EXPECT_GT(taken, 2);
  fs::remove_all(dir);
}

TEST(SameRunsTest, CandidatesCheckpointUnderTheIdsTheyHadWithout) {
  // The experiment's checkpoint_freq reaches the candidates (a stopped
  // search resumes them), and their ids are those of checkpoint_freq 0.
  std::string dirs[2];
  std::map<std::string, int64_t> trained[2];
  for (int k = 0; k < 2; ++k) {
    dirs[k] = (fs::temp_directory_path() / ("obspace-same-ck" + std::to_string(k) + "-" + std::to_string(getpid())))
                  .string();
    fs::remove_all(dirs[k]);
    const Experiment exp = ParseExperiment(std::string(R"(
tasks: [inverted_double_pendulum]
searches:
  paper: {steps: 1000, prune: false}
seeds: 1
sac_preset: paper
checkpoint_freq: )") + (k == 0 ? "0" : "250") + "\n",
                                           "same-ck");
    RunOptions opt;
    opt.exp_dir = dirs[k];
    opt.quiet = true;
    RunCountingExecutor exec;
    ASSERT_EQ(RunSearchStage(exp, opt, &exec).completed, 1);
    trained[k] = exec.checkpoint_freq();
  }
  ASSERT_FALSE(trained[1].empty());
  for (const auto& [id, freq] : trained[1]) EXPECT_EQ(freq, 250) << id;
  // Each space both runs finished has one id in both stores.
  std::map<std::string, std::string> id_of[2];
  for (int k = 0; k < 2; ++k) {
    auto store = ResultStore::Open(dirs[k] + "/store.sqlite", ResultStore::Mode::kExisting);
    for (const TrialRow& row : store->Trials("same-ck.search"))
      if (row.status == TrialStatus::kDone) id_of[k][row.spec.space] = row.spec.id;
  }
  int common = 0;
  for (const auto& [space, id] : id_of[1]) {
    if (!id_of[0].count(space)) continue;
    ++common;
    EXPECT_EQ(id, id_of[0][space]) << space;
  }
  EXPECT_GE(common, 2);
  // The folder's settings record reads the same either way.
  EXPECT_EQ(ReadTextFile(dirs[0] + "/searches/paper/inverted_double_pendulum/seed-0/search_job.txt"),
            ReadTextFile(dirs[1] + "/searches/paper/inverted_double_pendulum/seed-0/search_job.txt"));
  for (const std::string& d : dirs) fs::remove_all(d);
}

TEST(SameRunsTest, ARoundDecidedFromTheStoreStartsNothingMore) {
  // A second search of the same settings finds every candidate it needs in
  // the store (returns grow with the space, so each round accepts its first
  // candidate at once); the rest of each round must never start.
  const std::string dir = (fs::temp_directory_path() / ("obspace-same-round-" + std::to_string(getpid()))).string();
  fs::remove_all(dir);
  RunOptions opt;
  opt.exp_dir = dir;
  opt.quiet = true;
  const std::string one = R"(
tasks: [inverted_double_pendulum]
searches:
  paper: {steps: 1000, prune: false}
seeds: 1
sac_preset: paper
)";
  RunCountingExecutor first;
  ASSERT_EQ(RunSearchStage(ParseExperiment(one, "same-round"), opt, &first).completed, 1);
  // Keep only the candidates the first search decided on (its journal): a
  // candidate the second one starts (even one dropped at once) registers
  // itself again.
  {
    std::string keep;
    for (const SearchStep& st : ReadJournal(dir + "/searches/paper/inverted_double_pendulum/seed-0/search.journal"))
      keep += (keep.empty() ? "'" : ", '") + st.space + "'";
    ASSERT_FALSE(keep.empty());
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((dir + "/store.sqlite").c_str(), &db), SQLITE_OK);
    const std::string sql = "DELETE FROM trials WHERE status != 'done' OR space NOT IN (" + keep + ")";
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  const auto registered = [&] {
    return ResultStore::Open(dir + "/store.sqlite", ResultStore::Mode::kExisting)->Trials("same-round.search").size();
  };
  const size_t before = registered();
  std::string both = one;
  both.insert(both.find("seeds:"), "  twin: {steps: 1000, prune: false}\n");
  const Experiment two = ParseExperiment(both, "same-round");
  ASSERT_EQ(two.searches.size(), 2u);
  RunCountingExecutor second(8);  // a slot free for every speculative candidate at once
  const SearchStageSummary sum = RunSearchStage(two, opt, &second);
  ASSERT_EQ(sum.completed, 1);
  EXPECT_TRUE(second.runs().empty()) << second.runs().size() << " candidates of finished rounds were trained";
  EXPECT_EQ(registered(), before) << "candidates of finished rounds were started";
  EXPECT_EQ(sum.results[0].selected_space.ToString(), sum.results[1].selected_space.ToString());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace obspace
