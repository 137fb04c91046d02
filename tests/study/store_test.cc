// ResultStore: persistence across reopen, idempotent queueing, exact round
// trips, rejection of files that are not obspace stores, WAL mode, CSV export
// and consistency after a writer dies inside a transaction.
#include "obspace/study/store.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace obspace {
namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Bitwise equality, except that any NaN equals any NaN (SQLite keeps no payload).
bool SameDouble(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

// A raw connection for what the store's API deliberately cannot do.
class RawDb {
 public:
  explicit RawDb(const std::string& path) {
    if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) throw std::runtime_error("open " + path);
    sqlite3_busy_timeout(db_, 5000);
  }
  ~RawDb() { sqlite3_close(db_); }
  void Exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      std::string msg = err ? err : "?";
      sqlite3_free(err);
      throw std::runtime_error(sql + ": " + msg);
    }
  }
  // First column of the first row as text ("" when there is no row).
  std::string Query(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK)
      throw std::runtime_error(sql + ": " + sqlite3_errmsg(db_));
    std::string out;
    if (sqlite3_step(s) == SQLITE_ROW && sqlite3_column_text(s, 0))
      out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    sqlite3_finalize(s);
    return out;
  }
  sqlite3* get() { return db_; }

 private:
  sqlite3* db_ = nullptr;
};

TrialSpec MakeTrial(const std::string& id, const std::string& task, const std::string& space,
                    uint64_t seed, const std::string& experiment = "exp") {
  return TrialSpec{id, experiment, task, space, seed, 1000, "task: " + task + "\nseed: 1\n"};
}

// Doubles that trip up text or integer storage: shortest-repr edge cases,
// subnormals, integer-valued reals inside and outside SQLite's int packing
// range, infinities and NaN.
std::vector<double> TrickyDoubles() {
  return {0.1,
          1.0 / 3.0,
          -2.5e-300,
          5e-324,
          1.7976931348623157e308,
          123456789.12345679,
          2.0,
          -7.0,
          0x1p60,
          kInf,
          -kInf,
          kNaN,
          -1234.5,
          0.0,
          1e-17,
          -0.3333333333333333};
}

std::vector<EpisodeRecord> MakeEpisodes(int n, double base = 0.0) {
  std::vector<double> v = TrickyDoubles();
  std::vector<EpisodeRecord> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(EpisodeRecord{(i + 1) * 37, base + v[i % v.size()], 10 + i, i % 3 == 0});
  }
  return out;
}

std::vector<EvalResult> MakeEvals() {
  EvalResult a;
  a.step = 500;
  a.returns = {1.5, -2.25, 3.0};
  a.lengths = {10, 20, 30};
  a.mean = 0.75;
  a.std = 2.1360009363293826;
  EvalResult b;
  b.step = 1000;
  b.returns = {0.1, 1.0 / 3.0};
  b.lengths = {5, 5};
  b.mean = 0.21666666666666667;
  b.std = kNaN;
  return {a, b};
}

std::vector<std::string> ReadLines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string ReadBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("obspace_store_test_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "results.sqlite").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A store with experiment "exp" and trials a, b, c.
  std::unique_ptr<ResultStore> OpenWithTrials() {
    auto store = ResultStore::Open(path_);
    store->PutExperiment("exp", "name: exp\n");
    store->AddTrials({MakeTrial("a", "Hopper", "default", 1),
                      MakeTrial("b", "Hopper", "default", 2),
                      MakeTrial("c", "Walker2d", "default", 1)});
    return store;
  }

  // Expects Open to throw std::invalid_argument naming `path`; returns the message.
  static std::string ExpectRejected(const std::string& path) {
    try {
      ResultStore::Open(path);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      return e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "wrong exception type: " << e.what();
      return "";
    }
    ADD_FAILURE() << "Open accepted " << path;
    return "";
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(StoreTest, CreateThenReopenKeepsData) {
  ASSERT_FALSE(fs::exists(path_));
  {
    auto store = OpenWithTrials();
    EXPECT_TRUE(fs::exists(path_));
    store->MarkRunning("a");
    store->CompleteTrial("a", MakeEpisodes(5), MakeEvals(), Scores{1.25, 2.5, 3.75, 5}, 12.5);
    store->MarkFailed("b", "NaN in actor loss");
  }
  for (int reopen = 0; reopen < 2; ++reopen) {
    auto store = ResultStore::Open(path_);
    std::vector<TrialRow> rows = store->Trials("exp");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].spec.id, "a");
    EXPECT_EQ(rows[0].status, TrialStatus::kDone);
    EXPECT_EQ(rows[0].attempts, 1);
    EXPECT_EQ(rows[0].wall_seconds, 12.5);
    EXPECT_EQ(rows[0].spec.config_yaml, "task: Hopper\nseed: 1\n");
    EXPECT_EQ(rows[0].spec.steps, 1000);
    EXPECT_EQ(rows[1].status, TrialStatus::kFailed);
    EXPECT_EQ(rows[1].message, "NaN in actor loss");
    EXPECT_EQ(rows[2].status, TrialStatus::kQueued);
    EXPECT_EQ(store->Episodes("a").size(), 5u);
    EXPECT_EQ(store->Evaluations("a").size(), 2u);
    ASSERT_TRUE(store->TrialScores("a").has_value());
    EXPECT_EQ(store->TrialScores("a")->test, 3.75);
  }
}

TEST_F(StoreTest, OpenRefusesAnEmptyFileAndLeavesIt) {
  // obspace creates stores by rename, so a 0-byte file is a copy or disk gone
  // wrong: turning it into a new store would hide the loss.
  { std::ofstream(path_, std::ios::binary); }
  ASSERT_EQ(fs::file_size(path_), 0u);
  const std::string msg = ExpectRejected(path_);
  EXPECT_NE(msg.find("empty (0 bytes)"), std::string::npos) << msg;
  EXPECT_EQ(fs::file_size(path_), 0u);
}

TEST_F(StoreTest, ANewStoreAppearsWholeWithItsSchema) {
  {
    auto store = ResultStore::Open(path_);
    store->PutExperiment("exp", "");
    EXPECT_EQ(store->AddTrials({MakeTrial("a", "Hopper", "default", 1)}), 1);
  }
  EXPECT_FALSE(fs::exists(path_ + ".new"));
  RawDb raw(path_);
  EXPECT_EQ(raw.Query("SELECT value FROM meta WHERE key = 'app'"), "obspace");
  EXPECT_EQ(raw.Query("SELECT value FROM meta WHERE key = 'schema_version'"), "1");
}

TEST_F(StoreTest, ExistingModeNeverCreatesAStore) {
  try {
    ResultStore::Open(path_, ResultStore::Mode::kExisting);
    ADD_FAILURE() << "opened a store that does not exist";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no results store at '" + path_ + "'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path_));
  OpenWithTrials();
  EXPECT_EQ(ResultStore::Open(path_, ResultStore::Mode::kExisting)->Trials("exp").size(), 3u);
}

TEST_F(StoreTest, OpenRejectsAMissingDirectory) {
  ExpectRejected((dir_ / "no" / "such" / "dir" / "results.sqlite").string());
}

TEST_F(StoreTest, AddTrialsIsIdempotentAndNeverResetsStatus) {
  auto store = OpenWithTrials();
  EXPECT_EQ(store->AddTrials({MakeTrial("a", "Hopper", "default", 1)}), 0);
  store->MarkRunning("a");
  store->CompleteTrial("a", MakeEpisodes(3), MakeEvals(), Scores{1, 2, 3, 3}, 1.0);
  store->MarkRunning("b");
  store->MarkFailed("b", "boom");
  store->MarkRunning("c");

  // The same sweep queued again plus one new trial (and a duplicate inside the batch).
  EXPECT_EQ(store->AddTrials(
                {MakeTrial("a", "Hopper", "default", 1), MakeTrial("b", "Hopper", "default", 2),
                 MakeTrial("c", "Walker2d", "default", 1), MakeTrial("d", "Walker2d", "default", 2),
                 MakeTrial("d", "Walker2d", "default", 2)}),
            1);
  EXPECT_EQ(store->Trial("a")->status, TrialStatus::kDone);
  EXPECT_EQ(store->Trial("a")->attempts, 1);
  EXPECT_EQ(store->Episodes("a").size(), 3u);
  EXPECT_TRUE(store->TrialScores("a").has_value());
  EXPECT_EQ(store->Trial("b")->status, TrialStatus::kFailed);
  EXPECT_EQ(store->Trial("b")->message, "boom");
  EXPECT_EQ(store->Trial("c")->status, TrialStatus::kRunning);
  EXPECT_EQ(store->Trial("d")->status, TrialStatus::kQueued);
  EXPECT_EQ(store->Trial("d")->attempts, 0);
  EXPECT_EQ(store->Trials("exp").size(), 4u);
}

TEST_F(StoreTest, AddTrialsRejectsBadInputAllOrNothing) {
  auto store = OpenWithTrials();
  // Unknown experiment: the valid trial before it must not be inserted either.
  try {
    store->AddTrials(
        {MakeTrial("e", "Hopper", "default", 9), MakeTrial("f", "Hopper", "default", 9, "nope")});
    FAIL() << "unknown experiment accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'nope'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(store->Trial("e").has_value());
  // The same id with different content.
  try {
    store->AddTrials({MakeTrial("a", "Hopper", "default", 7)});
    FAIL() << "id clash accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'a'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(store->Trial("a")->spec.seed, 1u);
  EXPECT_THROW(store->AddTrials({MakeTrial("", "Hopper", "default", 1)}), std::invalid_argument);
  EXPECT_EQ(store->Trials("exp").size(), 3u);
}

TEST_F(StoreTest, MarkRunningIncrementsAttempts) {
  auto store = OpenWithTrials();
  EXPECT_EQ(store->Trial("a")->attempts, 0);
  store->MarkRunning("a");
  EXPECT_EQ(store->Trial("a")->status, TrialStatus::kRunning);
  EXPECT_EQ(store->Trial("a")->attempts, 1);
  store->MarkFailed("a", "out of memory");
  EXPECT_EQ(store->Trial("a")->status, TrialStatus::kFailed);
  EXPECT_EQ(store->Trial("a")->attempts, 1);
  store->MarkRunning("a");
  EXPECT_EQ(store->Trial("a")->attempts, 2);
  EXPECT_EQ(store->Trial("a")->message, "");
  EXPECT_EQ(store->Trial("b")->attempts, 0);
  EXPECT_THROW(store->MarkRunning("zzz"), std::invalid_argument);
  EXPECT_THROW(store->MarkFailed("zzz", "x"), std::invalid_argument);
  EXPECT_FALSE(store->Trial("zzz").has_value());
}

// Which program trained a trial: kept per trial, optional (stores whose
// trials were trained before provenance was recorded read as "").
TEST_F(StoreTest, ProvenanceIsKeptPerTrialAndOptional) {
  auto store = OpenWithTrials();
  store->MarkRunning("a");
  store->CompleteTrial("a", MakeEpisodes(3), MakeEvals(), Scores{1, 2, 3, 3}, 1.0);
  EXPECT_EQ(store->Trial("a")->provenance, "") << "no table yet";
  store->MarkRunning("b");
  store->CompleteTrial("b", MakeEpisodes(3), MakeEvals(), Scores{1, 2, 3, 3}, 1.0, "obspace 0.1.0 (abc)");
  store.reset();
  store = ResultStore::Open(path_);
  EXPECT_EQ(store->Trial("b")->provenance, "obspace 0.1.0 (abc)");
  EXPECT_EQ(store->Trial("a")->provenance, "");
  for (const TrialRow& r : store->Trials("exp")) EXPECT_EQ(r.provenance, r.spec.id == "b" ? "obspace 0.1.0 (abc)" : "");
  // A repeat by a program that records none leaves no stale provenance.
  store->CompleteTrial("b", MakeEpisodes(3), MakeEvals(), Scores{1, 2, 3, 3}, 1.0);
  EXPECT_EQ(store->Trial("b")->provenance, "");
  EXPECT_THROW(store->CompleteTrial("zzz", {}, {}, Scores{}, 1.0, "x"), std::invalid_argument);
}

TEST_F(StoreTest, CompleteTrialRoundTripsExactly) {
  auto store = OpenWithTrials();
  const std::vector<EpisodeRecord> episodes = MakeEpisodes(40);
  const std::vector<EvalResult> evals = MakeEvals();
  const Scores scores{0.1, 1.0 / 3.0, -kInf, 40};
  store->MarkRunning("a");
  store->CompleteTrial("a", episodes, evals, scores, 0.30000000000000004);
  store.reset();  // read back through a fresh connection, from disk
  store = ResultStore::Open(path_);

  std::vector<EpisodeRecord> got = store->Episodes("a");
  ASSERT_EQ(got.size(), episodes.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].step, episodes[i].step) << i;
    EXPECT_TRUE(SameDouble(got[i].ret, episodes[i].ret)) << i << ": " << got[i].ret;
    EXPECT_EQ(got[i].length, episodes[i].length) << i;
    EXPECT_EQ(got[i].terminated, episodes[i].terminated) << i;
  }
  std::vector<EvalPoint> points = store->Evaluations("a");
  ASSERT_EQ(points.size(), 2u);
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(points[i].step, evals[i].step);
    EXPECT_TRUE(SameDouble(points[i].mean, evals[i].mean));
    EXPECT_TRUE(SameDouble(points[i].std, evals[i].std));
  }
  std::optional<Scores> s = store->TrialScores("a");
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(SameDouble(s->all, scores.all));
  EXPECT_TRUE(SameDouble(s->half, scores.half));
  EXPECT_TRUE(SameDouble(s->test, scores.test));
  EXPECT_EQ(s->episodes, 40);
  TrialRow row = *store->Trial("a");
  EXPECT_EQ(row.status, TrialStatus::kDone);
  EXPECT_TRUE(SameDouble(row.wall_seconds, 0.30000000000000004));
  EXPECT_FALSE(store->TrialScores("b").has_value());
  EXPECT_TRUE(store->Episodes("b").empty());
}

TEST_F(StoreTest, CompleteTrialReplacesOnRepeat) {
  auto store = OpenWithTrials();
  store->CompleteTrial("a", MakeEpisodes(30), MakeEvals(), Scores{1, 1, 1, 30}, 5.0);
  store->CompleteTrial("b", MakeEpisodes(4), MakeEvals(), Scores{9, 9, 9, 4}, 6.0);
  EvalResult only;
  only.step = 250;
  only.returns = {4.0};
  only.mean = 4.0;
  only.std = 0.0;
  store->CompleteTrial("a", MakeEpisodes(2, 100.0), {only}, Scores{2, 3, 4, 2}, 7.0);

  std::vector<EpisodeRecord> got = store->Episodes("a");
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].ret, 100.1);
  std::vector<EvalPoint> points = store->Evaluations("a");
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].step, 250);
  EXPECT_EQ(store->TrialScores("a")->half, 3.0);
  EXPECT_EQ(store->TrialScores("a")->episodes, 2);
  EXPECT_EQ(store->Trial("a")->wall_seconds, 7.0);
  // The other trial is untouched.
  EXPECT_EQ(store->Episodes("b").size(), 4u);
  EXPECT_EQ(store->TrialScores("b")->all, 9.0);
}

TEST_F(StoreTest, CompleteTrialFailureLeavesNothingBehind) {
  auto store = OpenWithTrials();
  EXPECT_THROW(store->CompleteTrial("zzz", MakeEpisodes(3), {}, Scores{}, 1.0),
               std::invalid_argument);
  // Two evaluations at one step: rejected after the episodes were inserted.
  std::vector<EvalResult> twice = MakeEvals();
  twice[1].step = twice[0].step;
  store->MarkRunning("a");
  EXPECT_THROW(store->CompleteTrial("a", MakeEpisodes(3), twice, Scores{}, 1.0),
               std::invalid_argument);
  EXPECT_EQ(store->Trial("a")->status, TrialStatus::kRunning);
  EXPECT_TRUE(store->Episodes("a").empty());
  EXPECT_TRUE(store->Evaluations("a").empty());
  EXPECT_FALSE(store->TrialScores("a").has_value());
  RawDb raw(path_);
  EXPECT_EQ(raw.Query("SELECT count(*) FROM episodes"), "0");
}

TEST_F(StoreTest, RequeueRunningResetsOnlyRunningTrials) {
  auto store = OpenWithTrials();
  store->PutExperiment("other", "");
  store->AddTrials(
      {MakeTrial("d", "Hopper", "default", 3), MakeTrial("x", "Hopper", "v", 1, "other")});
  store->MarkRunning("a");
  store->MarkRunning("b");
  store->MarkRunning("c");
  store->CompleteTrial("c", MakeEpisodes(1), {}, Scores{}, 1.0);
  store->MarkRunning("d");
  store->MarkFailed("d", "bad");
  store->MarkRunning("x");
  EXPECT_EQ(store->RequeueRunning(), 3);  // a, b, x
  EXPECT_EQ(store->Trial("a")->status, TrialStatus::kQueued);
  EXPECT_EQ(store->Trial("a")->attempts, 1);
  EXPECT_EQ(store->Trial("b")->status, TrialStatus::kQueued);
  EXPECT_EQ(store->Trial("x")->status, TrialStatus::kQueued);
  EXPECT_EQ(store->Trial("c")->status, TrialStatus::kDone);
  EXPECT_EQ(store->Trial("d")->status, TrialStatus::kFailed);
  EXPECT_EQ(store->RequeueRunning(), 0);
}

TEST_F(StoreTest, DropUnstartedNotInRemovesOnlyNeverStartedRowsTheFileNoLongerLists) {
  auto store = OpenWithTrials();  // a, b, c of "exp"
  store->PutExperiment("other", "");
  store->AddTrials({MakeTrial("d", "Hopper", "default", 3), MakeTrial("e", "Hopper", "default", 4),
                    TrialSpec{"k", "exp", "Hopper", "default", 5, 1000, "task: Hopper\nseed: 5\n", "run-key"},
                    MakeTrial("x", "Hopper", "v", 1, "other")});
  store->MarkRunning("b");  // started, then requeued after a kill: it has a checkpoint to resume
  store->RequeueRunning();
  store->MarkRunning("c");
  store->CompleteTrial("c", MakeEpisodes(1), {}, Scores{}, 1.0);
  store->MarkRunning("d");
  store->MarkFailed("d", "bad");
  // The file now lists a only: e and k were queued by its earlier version and
  // never started; b, c and d started; x is another experiment's.
  EXPECT_EQ(store->DropUnstartedNotIn("exp", {"a"}), 2);
  EXPECT_FALSE(store->Trial("e").has_value());
  EXPECT_FALSE(store->Trial("k").has_value());
  EXPECT_EQ(store->StoredRunKey("k"), "");
  EXPECT_EQ(store->Trial("a")->status, TrialStatus::kQueued);
  EXPECT_EQ(store->Trial("b")->status, TrialStatus::kQueued);
  EXPECT_EQ(store->Trial("b")->attempts, 1);
  EXPECT_EQ(store->Trial("c")->status, TrialStatus::kDone);
  EXPECT_EQ(store->Trial("d")->status, TrialStatus::kFailed);
  EXPECT_EQ(store->Trial("x")->status, TrialStatus::kQueued);
  EXPECT_EQ(store->DropUnstartedNotIn("exp", {"a"}), 0);
  EXPECT_EQ(store->Trials("exp").size(), 4u);  // a, b, c, d
}

TEST_F(StoreTest, TrialsAreOrderedByTaskSpaceSeed) {
  auto store = ResultStore::Open(path_);
  store->PutExperiment("exp", "");
  store->PutExperiment("other", "");
  const uint64_t big = (uint64_t{1} << 63) + 5;  // stored as a negative int64
  store->AddTrials({MakeTrial("t1", "Walker2d", "default", 1), MakeTrial("t2", "Hopper", "full", 2),
                    MakeTrial("t3", "Hopper", "default", big),
                    MakeTrial("t4", "Hopper", "default", 10),
                    MakeTrial("t5", "Hopper", "default", 2), MakeTrial("t6", "Ant", "zeta", 0),
                    MakeTrial("o1", "Aardvark", "default", 0, "other")});
  std::vector<std::string> ids;
  for (const TrialRow& r : store->Trials("exp")) ids.push_back(r.spec.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"t6", "t5", "t4", "t3", "t2", "t1"}));
  EXPECT_EQ(store->Trial("t3")->spec.seed, big);
  EXPECT_EQ(store->Trials("other").size(), 1u);
  EXPECT_TRUE(store->Trials("missing").empty());
}

TEST_F(StoreTest, PutExperimentUpserts) {
  auto store = ResultStore::Open(path_);
  store->PutExperiment("exp", "v: 1\n");
  store->PutExperiment("exp", "v: 2\n");
  store.reset();
  RawDb raw(path_);
  EXPECT_EQ(raw.Query("SELECT count(*) FROM experiments"), "1");
  EXPECT_EQ(raw.Query("SELECT yaml FROM experiments WHERE name = 'exp'"), "v: 2\n");
}

TEST_F(StoreTest, RejectsTextFile) {
  std::ofstream(path_) << "task: Hopper\nspace: default\n";
  std::string msg = ExpectRejected(path_);
  EXPECT_NE(msg.find("not an SQLite database"), std::string::npos) << msg;
  EXPECT_EQ(ReadBytes(path_), "task: Hopper\nspace: default\n");  // left untouched
}

TEST_F(StoreTest, RejectsRandomBytes) {
  std::mt19937 gen(42);
  std::string bytes(8192, '\0');
  for (char& c : bytes) c = static_cast<char>(gen() & 0xff);
  std::ofstream(path_, std::ios::binary) << bytes;
  ExpectRejected(path_);
  EXPECT_EQ(ReadBytes(path_), bytes);
}

TEST_F(StoreTest, RejectsTruncatedStore) {
  {
    auto store = OpenWithTrials();
    store->CompleteTrial("a", MakeEpisodes(3000), MakeEvals(), Scores{}, 1.0);
    store->CompleteTrial("b", MakeEpisodes(3000), MakeEvals(), Scores{}, 1.0);
  }
  // Closing the last connection checkpoints the WAL into the main file.
  ASSERT_FALSE(fs::exists(path_ + "-wal"));
  const std::string copy = (dir_ / "truncated.sqlite").string();
  fs::copy_file(path_, copy);
  const auto size = fs::file_size(copy);
  ASSERT_GT(size, 16u * 4096u);
  fs::resize_file(copy, size / 2);
  std::string msg = ExpectRejected(copy);
  EXPECT_NE(msg.find("corrupt"), std::string::npos) << msg;
  // The original still opens.
  EXPECT_EQ(ResultStore::Open(path_)->Episodes("a").size(), 3000u);
}

TEST_F(StoreTest, RejectsForeignSqliteDatabase) {
  {
    RawDb raw(path_);
    raw.Exec("CREATE TABLE foo(x INTEGER); INSERT INTO foo VALUES (1);");
  }
  const std::string before = ReadBytes(path_);
  std::string msg = ExpectRejected(path_);
  EXPECT_NE(msg.find("not an obspace store"), std::string::npos) << msg;
  EXPECT_NE(msg.find("foo"), std::string::npos) << msg;
  // Neither initialized nor switched to WAL.
  EXPECT_EQ(ReadBytes(path_), before);
  EXPECT_FALSE(fs::exists(path_ + "-wal"));
}

TEST_F(StoreTest, RejectsForeignMetaTableAndNewerSchema) {
  {
    RawDb raw(path_);
    raw.Exec("CREATE TABLE meta(key TEXT, value TEXT); INSERT INTO meta VALUES ('app', 'other');");
  }
  ExpectRejected(path_);
  fs::remove(path_);
  OpenWithTrials().reset();
  {
    RawDb raw(path_);
    raw.Exec("UPDATE meta SET value = '99' WHERE key = 'schema_version'");
  }
  std::string msg = ExpectRejected(path_);
  EXPECT_NE(msg.find("newer"), std::string::npos) << msg;
}

TEST_F(StoreTest, UsesWalMode) {
  auto store = OpenWithTrials();
  RawDb raw(path_);
  EXPECT_EQ(raw.Query("PRAGMA journal_mode"), "wal");
  // A reader in the middle of a read transaction does not block the writer.
  raw.Exec("BEGIN");
  EXPECT_EQ(raw.Query("SELECT count(*) FROM trials"), "3");
  store->CompleteTrial("a", MakeEpisodes(3), {}, Scores{}, 1.0);
  EXPECT_EQ(raw.Query("SELECT count(*) FROM episodes"), "0");  // its snapshot
  raw.Exec("COMMIT");
  EXPECT_EQ(raw.Query("SELECT count(*) FROM episodes"), "3");
}

TEST_F(StoreTest, ExportCsvWritesThreeFlatFiles) {
  auto store = OpenWithTrials();
  store->PutExperiment("other", "");
  store->AddTrials({MakeTrial("x", "Hopper", "default", 1, "other")});
  store->CompleteTrial("x", MakeEpisodes(9), MakeEvals(), Scores{}, 1.0);
  std::vector<EpisodeRecord> episodes = {
      {100, 0.1, 100, true}, {250, -2.5, 150, false}, {300, 1.0 / 3.0, 50, false}};
  store->MarkRunning("b");
  store->CompleteTrial("b", episodes, MakeEvals(), Scores{0.5, 0.25, 0.125, 3}, 2.5,
                       "obspace 0.1.0 (abc); MuJoCo 2.2.2; OpenBLAS 0.3.21");
  store->MarkRunning("c");
  store->MarkFailed("c", "diverged, \"NaN\" in Q");

  const fs::path out = dir_ / "csv" / "exp";
  store->ExportCsv("exp", out.string());

  std::vector<std::string> trials = ReadLines(out / "trials.csv");
  ASSERT_EQ(trials.size(), 4u);  // header + a, b, c
  EXPECT_EQ(trials[0],
            "trial_id,experiment,task,space,seed,steps,status,attempts,wall_seconds,message,"
            "all_score,half_score,test_score,episodes,provenance");
  EXPECT_EQ(trials[1], "a,exp,Hopper,default,1,1000,queued,0,0,,,,,,");
  EXPECT_EQ(trials[2], "b,exp,Hopper,default,2,1000,done,1,2.5,,0.5,0.25,0.125,3,obspace 0.1.0 (abc); MuJoCo 2.2.2; OpenBLAS 0.3.21");
  EXPECT_EQ(trials[3],
            "c,exp,Walker2d,default,1,1000,failed,1,0,\"diverged, \"\"NaN\"\" in Q\",,,,,");

  std::vector<std::string> evals = ReadLines(out / "evaluations.csv");
  ASSERT_EQ(evals.size(), 3u);
  EXPECT_EQ(evals[0], "trial_id,task,space,seed,step,mean,std,returns");
  EXPECT_EQ(evals[1], "b,Hopper,default,2,500,0.75,2.1360009363293826,1.5 -2.25 3");
  // NaN std is NULL in SQLite: an empty field, which pandas reads as NaN.
  EXPECT_EQ(evals[2], "b,Hopper,default,2,1000,0.21666666666666667,,0.1 0.3333333333333333");

  std::vector<std::string> eps = ReadLines(out / "episodes.csv");
  ASSERT_EQ(eps.size(), 4u);
  EXPECT_EQ(eps[0], "trial_id,task,space,seed,step,return,length,terminated");
  EXPECT_EQ(eps[1], "b,Hopper,default,2,100,0.1,100,1");
  EXPECT_EQ(eps[2], "b,Hopper,default,2,250,-2.5,150,0");
  EXPECT_EQ(eps[3], "b,Hopper,default,2,300,0.3333333333333333,50,0");
  EXPECT_FALSE(fs::exists(out / "episodes.csv.tmp"));

  try {
    store->ExportCsv("missing", out.string());
    FAIL() << "unknown experiment exported";
  } catch (const std::invalid_argument& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("'missing'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("exp, other"), std::string::npos) << msg;
  }
}

// Runs `child` in a forked process and returns its exit status (-1 if it did
// not exit normally). The child reports failure through its exit code only.
template <typename F>
int RunInChild(F child) {
  pid_t pid = fork();
  if (pid == 0) {
    int code = 1;
    try {
      code = child();
    } catch (...) {
      code = 2;
    }
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(StoreTest, WriterDyingInsideATransactionLeavesNoTrace) {
  OpenWithTrials()->MarkRunning("a");
  // No connection crosses fork(): the parent's store is closed here.
  int code = RunInChild([this] {
    auto store = ResultStore::Open(path_);
    RawDb raw(path_);
    // A tiny page cache makes SQLite spill uncommitted pages into the WAL,
    // as a long CompleteTrial would.
    raw.Exec("PRAGMA cache_size = 5");
    raw.Exec("BEGIN IMMEDIATE");
    raw.Exec("DELETE FROM episodes WHERE trial_id = 'a'");
    for (int i = 0; i < 5000; ++i) {
      raw.Exec("INSERT INTO episodes VALUES ('a', " + std::to_string(i) + ", " +
               std::to_string(i * 10) + ", 1.5, 10, 0)");
    }
    raw.Exec("INSERT INTO scores VALUES ('a', 1, 2, 3, 5000)");
    raw.Exec("UPDATE trials SET status = 'done' WHERE id = 'a'");
    if (!fs::exists(path_ + "-wal") || fs::file_size(path_ + "-wal") == 0) return 3;
    _exit(0);  // dies holding the write lock, without COMMIT
    return 0;
  });
  ASSERT_EQ(code, 0);

  auto store = ResultStore::Open(path_);
  EXPECT_EQ(store->Trial("a")->status, TrialStatus::kRunning);
  EXPECT_TRUE(store->Episodes("a").empty());
  EXPECT_FALSE(store->TrialScores("a").has_value());
  RawDb raw(path_);
  EXPECT_EQ(raw.Query("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(raw.Query("SELECT count(*) FROM episodes"), "0");
  // The dead writer's lock is gone: the trial completes normally.
  EXPECT_EQ(store->RequeueRunning(), 1);
  store->CompleteTrial("a", MakeEpisodes(7), MakeEvals(), Scores{}, 1.0);
  EXPECT_EQ(store->Episodes("a").size(), 7u);
}

TEST_F(StoreTest, KilledDuringCompleteTrialKeepsOneWholeResult) {
  OpenWithTrials().reset();
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  pid_t pid = fork();
  if (pid == 0) {
    close(ready[0]);
    try {
      auto store = ResultStore::Open(path_);
      store->MarkRunning("a");
      // Round k writes k as every return and as the All score, so a mix of
      // two rounds is visible.
      for (int k = 1;; ++k) {
        std::vector<EpisodeRecord> episodes(4000,
                                            EpisodeRecord{1, static_cast<double>(k), 1, false});
        store->CompleteTrial("a", episodes, MakeEvals(), Scores{static_cast<double>(k), 0, 0, k},
                             1.0);
        if (k == 1 && write(ready[1], "x", 1) != 1) _exit(4);
      }
    } catch (...) {
      _exit(2);
    }
  }
  close(ready[1]);
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1);
  close(ready[0]);
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);

  auto store = ResultStore::Open(path_);
  EXPECT_EQ(store->Trial("a")->status, TrialStatus::kDone);
  std::optional<Scores> scores = store->TrialScores("a");
  ASSERT_TRUE(scores.has_value());
  EXPECT_GE(scores->all, 1.0);
  std::vector<EpisodeRecord> episodes = store->Episodes("a");
  ASSERT_EQ(episodes.size(), 4000u);
  for (const EpisodeRecord& e : episodes) ASSERT_EQ(e.ret, scores->all);
  EXPECT_EQ(store->Evaluations("a").size(), 2u);
}

TEST(TrialStatusNameTest, NamesEveryStatus) {
  EXPECT_STREQ(TrialStatusName(TrialStatus::kQueued), "queued");
  EXPECT_STREQ(TrialStatusName(TrialStatus::kRunning), "running");
  EXPECT_STREQ(TrialStatusName(TrialStatus::kDone), "done");
  EXPECT_STREQ(TrialStatusName(TrialStatus::kFailed), "failed");
}

}  // namespace
}  // namespace obspace
