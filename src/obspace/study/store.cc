#include "obspace/study/store.h"

#include "obspace/util/files.h"
#include "obspace/util/numbers.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace obspace {
namespace {

// Version 1 is the first. A later version adds tables (search, importance)
// with CREATE TABLE statements of its own, bumps this number and migrates
// older stores in Open, one version at a time.
constexpr int kSchemaVersion = 1;
constexpr const char* kApp = "obspace";
// Readers and the single writer wait this long for each other's locks.
constexpr int kBusyTimeoutMs = 5000;

constexpr const char* kSchema = R"sql(
CREATE TABLE meta(
  key TEXT PRIMARY KEY,
  value TEXT NOT NULL);
CREATE TABLE experiments(
  name TEXT PRIMARY KEY,
  yaml TEXT NOT NULL,
  created TEXT NOT NULL);
CREATE TABLE trials(
  id TEXT PRIMARY KEY,
  experiment TEXT NOT NULL REFERENCES experiments(name),
  task TEXT NOT NULL,
  space TEXT NOT NULL,
  seed INTEGER NOT NULL,  -- the uint64 seed's bit pattern as int64
  steps INTEGER NOT NULL,
  config_yaml TEXT NOT NULL,
  status TEXT NOT NULL CHECK(status IN ('queued', 'running', 'done', 'failed')),
  message TEXT NOT NULL DEFAULT '',
  attempts INTEGER NOT NULL DEFAULT 0,
  wall_seconds REAL DEFAULT 0,
  updated TEXT NOT NULL);
CREATE INDEX trials_by_experiment ON trials(experiment, task, space, seed);
CREATE INDEX trials_by_status ON trials(status);
CREATE TABLE evaluations(
  trial_id TEXT NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  step INTEGER NOT NULL,
  mean REAL,
  std REAL,
  returns TEXT NOT NULL,  -- space-separated, shortest round-trip doubles
  PRIMARY KEY(trial_id, step)) WITHOUT ROWID;
CREATE TABLE episodes(
  trial_id TEXT NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  idx INTEGER NOT NULL,
  step INTEGER NOT NULL,
  ret REAL,
  length INTEGER NOT NULL,
  terminated INTEGER NOT NULL,
  PRIMARY KEY(trial_id, idx)) WITHOUT ROWID;
CREATE TABLE scores(
  trial_id TEXT PRIMARY KEY REFERENCES trials(id) ON DELETE CASCADE,
  all_score REAL,
  half_score REAL,
  test_score REAL,
  episodes INTEGER NOT NULL);
)sql";

// Added after schema 1 was fixed: created by the first CompleteTrial that
// has a provenance (older programs ignore it; readers treat it as optional).
// Added 2026-12-18 the same way (stores of schema 1 gain it on first use):
// each trial's run key as registered, which a stored config cannot give back
// for a task file (its content may have changed since).
constexpr const char* kRunKeyTable = R"sql(
CREATE TABLE IF NOT EXISTS trial_run_keys(
  trial_id TEXT PRIMARY KEY REFERENCES trials(id) ON DELETE CASCADE,
  run_key TEXT NOT NULL);
)sql";

constexpr const char* kProvenanceTable = R"sql(
CREATE TABLE IF NOT EXISTS trial_provenance(
  trial_id TEXT PRIMARY KEY REFERENCES trials(id) ON DELETE CASCADE,
  provenance TEXT NOT NULL);
)sql";

// Tables Open requires of a store of kSchemaVersion.
constexpr const char* kTables[] = {"meta",        "experiments", "trials",
                                   "evaluations", "episodes",    "scores"};

// Seeds are uint64 stored as int64: sorting on (seed < 0, seed) restores the
// unsigned order (seeds >= 2^63 are the negative ones).
constexpr const char* kTrialOrder = "t.task, t.space, t.seed < 0, t.seed, t.steps, t.id";

// An SQLite failure with its result code (Open maps codes to reasons).
class SqliteError : public std::runtime_error {
 public:
  SqliteError(sqlite3* db, const std::string& path, int code, std::string_view what)
      : std::runtime_error(fmt::format("results store '{}': {}: {}", path, what,
                                       db ? sqlite3_errmsg(db) : sqlite3_errstr(code))),
        code_(code),
        reason_(db ? sqlite3_errmsg(db) : sqlite3_errstr(code)) {}
  int code() const { return code_; }
  int primary_code() const { return code_ & 0xff; }
  const std::string& reason() const { return reason_; }

 private:
  int code_;
  std::string reason_;
};

// The start of a statement, for error messages.
std::string_view Abbrev(std::string_view sql) {
  while (!sql.empty() && (sql.front() == ' ' || sql.front() == '\n')) sql.remove_prefix(1);
  return sql.substr(0, std::min<size_t>(sql.find_first_of("(\n"), 48));
}

void Exec(sqlite3* db, const std::string& path, const char* sql) {
  char* err = nullptr;
  int rc = sqlite3_exec(db, sql, nullptr, nullptr, &err);
  sqlite3_free(err);  // sqlite3_errmsg still holds the same text
  if (rc != SQLITE_OK) throw SqliteError(db, path, rc, fmt::format("'{}' failed", Abbrev(sql)));
}

struct StmtFinalizer {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};

// A prepared statement with bound parameters; values never enter SQL text.
class Stmt {
 public:
  Stmt(sqlite3* db, const std::string& path, std::string_view sql)
      : db_(db), path_(path), sql_(Abbrev(sql)) {
    sqlite3_stmt* raw = nullptr;
    int rc = sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &raw, nullptr);
    stmt_.reset(raw);
    if (rc != SQLITE_OK) Fail(rc, "preparing");
  }

  Stmt& BindText(int i, std::string_view v) {
    Check(
        sqlite3_bind_text(stmt_.get(), i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Stmt& BindInt(int i, int64_t v) {
    Check(sqlite3_bind_int64(stmt_.get(), i, v));
    return *this;
  }
  // SQLite stores NaN as NULL; Real() reads NULL back as NaN.
  Stmt& BindReal(int i, double v) {
    Check(sqlite3_bind_double(stmt_.get(), i, v));
    return *this;
  }

  // Returns true when a row is ready, false when the statement is done.
  bool Step() {
    int rc = sqlite3_step(stmt_.get());
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    Fail(rc, "running");
  }
  // Runs a statement that returns no rows; returns the rows it changed.
  int Run() {
    while (Step()) {
    }
    return sqlite3_changes(db_);
  }
  // Makes the statement ready for new bindings.
  void Reset() {
    sqlite3_reset(stmt_.get());
    sqlite3_clear_bindings(stmt_.get());
  }

  bool Null(int c) const { return sqlite3_column_type(stmt_.get(), c) == SQLITE_NULL; }
  int64_t Int(int c) const { return sqlite3_column_int64(stmt_.get(), c); }
  double Real(int c) const {
    return Null(c) ? std::numeric_limits<double>::quiet_NaN()
                   : sqlite3_column_double(stmt_.get(), c);
  }
  std::string Text(int c) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_.get(), c));
    return p ? std::string(p, sqlite3_column_bytes(stmt_.get(), c)) : std::string();
  }
  int Columns() const { return sqlite3_column_count(stmt_.get()); }
  int Type(int c) const { return sqlite3_column_type(stmt_.get(), c); }

 private:
  void Check(int rc) {
    if (rc != SQLITE_OK) Fail(rc, "binding");
  }
  [[noreturn]] void Fail(int rc, const char* doing) {
    throw SqliteError(db_, path_, rc, fmt::format("{} '{}'", doing, sql_));
  }

  sqlite3* db_;
  const std::string& path_;
  std::string sql_;
  std::unique_ptr<sqlite3_stmt, StmtFinalizer> stmt_;
};

// Rolls back unless Commit() ran, so an exception leaves the store unchanged.
class Transaction {
 public:
  // IMMEDIATE takes the write lock up front (no deadlock on lock upgrade);
  // plain BEGIN is a read snapshot.
  Transaction(sqlite3* db, const std::string& path, const char* begin = "BEGIN IMMEDIATE")
      : db_(db), path_(path) {
    Exec(db, path, begin);
  }
  ~Transaction() {
    if (db_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  void Commit() {
    Exec(db_, path_, "COMMIT");
    db_ = nullptr;
  }

 private:
  sqlite3* db_;
  const std::string& path_;
};

[[noreturn]] void Reject(const std::string& path, std::string_view reason) {
  throw std::invalid_argument(fmt::format("cannot open results store '{}': {}", path, reason));
}

TrialStatus ParseStatus(const std::string& s, const std::string& path) {
  for (TrialStatus t :
       {TrialStatus::kQueued, TrialStatus::kRunning, TrialStatus::kDone, TrialStatus::kFailed})
    if (s == TrialStatusName(t)) return t;
  throw std::runtime_error(fmt::format("results store '{}': unknown trial status '{}'", path, s));
}

// Column order of kTrialColumns, read by ReadTrial.
constexpr const char* kTrialColumns =
    "t.id, t.experiment, t.task, t.space, t.seed, t.steps, t.config_yaml, t.status, "
    "t.message, t.attempts, t.wall_seconds";

TrialRow ReadTrial(const Stmt& s, const std::string& path) {
  TrialRow r;
  r.spec.id = s.Text(0);
  r.spec.experiment = s.Text(1);
  r.spec.task = s.Text(2);
  r.spec.space = s.Text(3);
  r.spec.seed = static_cast<uint64_t>(s.Int(4));
  r.spec.steps = s.Int(5);
  r.spec.config_yaml = s.Text(6);
  r.status = ParseStatus(s.Text(7), path);
  r.message = s.Text(8);
  r.attempts = static_cast<int>(s.Int(9));
  r.wall_seconds = s.Real(10);
  r.provenance = s.Text(11);
  return r;
}

bool HasTable(sqlite3* db, const std::string& path, const char* name) {
  Stmt has(db, path, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
  has.BindText(1, name);
  return has.Step() && has.Int(0) > 0;
}

// "SELECT <trial columns>, <provenance> FROM trials t [LEFT JOIN trial_provenance]":
// the provenance column is '' in stores without the table.
std::string SelectTrials(sqlite3* db, const std::string& path) {
  const bool table = HasTable(db, path, "trial_provenance");
  return fmt::format("SELECT {}, {} FROM trials t {}", kTrialColumns, table ? "coalesce(p.provenance, '')" : "''",
                     table ? "LEFT JOIN trial_provenance p ON p.trial_id = t.id" : "");
}

// Shortest text that parses back to the same double ("nan", "inf" included).
std::string FormatDouble(double v) { return fmt::format("{}", v); }

std::string JoinReturns(const std::vector<double>& returns) {
  std::string out;
  for (size_t i = 0; i < returns.size(); ++i) {
    if (i) out += ' ';
    out += FormatDouble(returns[i]);
  }
  return out;
}

// RFC 4180 quoting, only where a field needs it.
std::string CsvField(std::string_view v) {
  if (v.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(v);
  std::string out = "\"";
  for (char c : v) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

// Writes the header and every row of `s` to `file`; NULL becomes an empty
// field (pandas reads NaN). Column `seed_col` holds a uint64 seed.
void WriteCsv(const std::filesystem::path& file, std::string_view header, Stmt& s, int seed_col) {
  std::string out(header);
  out += '\n';
  while (s.Step()) {
    for (int c = 0; c < s.Columns(); ++c) {
      if (c) out += ',';
      if (c == seed_col) {
        out += fmt::format("{}", static_cast<uint64_t>(s.Int(c)));
        continue;
      }
      switch (s.Type(c)) {
        case SQLITE_NULL:
          break;
        case SQLITE_INTEGER:
          out += fmt::format("{}", s.Int(c));
          break;
        case SQLITE_FLOAT:
          out += FormatDouble(s.Real(c));
          break;
        default:
          out += CsvField(s.Text(c));
          break;
      }
    }
    out += '\n';
  }
  // Whole or not at all: a reader never sees half a file.
  WriteFileAtomic(file.string(), out);
}

// Creates the schema when the database has no objects yet. Re-checks inside
// the write transaction: another process may have initialized it meanwhile.
void InitializeIfEmpty(sqlite3* db, const std::string& path) {
  Transaction tx(db, path);
  {
    Stmt count(db, path, "SELECT count(*) FROM sqlite_master");
    if (count.Step() && count.Int(0) != 0) return;  // rolls back the empty transaction
  }
  Exec(db, path, kSchema);
  {
    Stmt meta(db, path, "INSERT INTO meta(key, value) VALUES (?, ?)");
    meta.BindText(1, "app").BindText(2, kApp).Run();
    meta.Reset();
    meta.BindText(1, "schema_version").BindText(2, std::to_string(kSchemaVersion)).Run();
  }
  tx.Commit();
}

// Throws std::invalid_argument unless `db` is a healthy obspace store this
// build can read.
void Validate(sqlite3* db, const std::string& path) {
  // quick_check walks every b-tree page: a truncated or overwritten file is
  // caught here rather than in the middle of a sweep.
  Stmt check(db, path, "PRAGMA quick_check(1)");
  if (check.Step() && check.Text(0) != "ok")
    Reject(path, "the database is corrupt (" + check.Text(0) + ")");
  std::set<std::string> tables;
  Stmt list(db, path, "SELECT name FROM sqlite_master WHERE type = 'table'");
  while (list.Step()) tables.insert(list.Text(0));
  if (!tables.count("meta")) {
    std::string names;
    for (const std::string& t : tables) names += (names.empty() ? "" : ", ") + t;
    Reject(path, fmt::format("an SQLite database but not an obspace store (tables: {}; "
                             "no obspace meta table)",
                             names));
  }
  std::string app, version;
  try {
    Stmt meta(db, path, "SELECT key, value FROM meta WHERE key IN ('app', 'schema_version')");
    while (meta.Step()) (meta.Text(0) == "app" ? app : version) = meta.Text(1);
  } catch (const SqliteError& e) {
    Reject(path,
           "an SQLite database but not an obspace store (its meta table: " + e.reason() + ")");
  }
  if (app != kApp) {
    Reject(path,
           fmt::format("an SQLite database but not an obspace store (meta app is '{}')", app));
  }
  const int64_t v = ReadInteger(version).value_or(0);
  if (v > kSchemaVersion) {
    Reject(path, fmt::format("written by a newer obspace (schema version {}; this build reads "
                             "up to {})",
                             v, kSchemaVersion));
  }
  if (v < 1) Reject(path, fmt::format("invalid schema version '{}'", version));
  for (const char* t : kTables)
    if (!tables.count(t)) Reject(path, fmt::format("the store lacks its table '{}'", t));
}

}  // namespace

void SqliteCloser::operator()(sqlite3* db) const { sqlite3_close_v2(db); }

const char* TrialStatusName(TrialStatus status) {
  switch (status) {
    case TrialStatus::kQueued:
      return "queued";
    case TrialStatus::kRunning:
      return "running";
    case TrialStatus::kDone:
      return "done";
    case TrialStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

ResultStore::ResultStore(std::string path, std::unique_ptr<sqlite3, SqliteCloser> db)
    : path_(std::move(path)), db_(std::move(db)) {}

ResultStore::~ResultStore() = default;

namespace {

// Creates a new store at `path` without a window in which a crash leaves a
// half-made file there: the schema is written into path.new, which is then
// linked into place (link fails if another process made one meanwhile).
void CreateStore(const std::string& path) {
  const std::string tmp = path + ".new." + std::to_string(::getpid());
  std::filesystem::remove(tmp);
  {
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(tmp.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    std::unique_ptr<sqlite3, SqliteCloser> db(raw);
    if (rc != SQLITE_OK) Reject(path, db ? sqlite3_errmsg(db.get()) : sqlite3_errstr(rc));
    try {
      InitializeIfEmpty(db.get(), tmp);
      Stmt wal(db.get(), tmp, "PRAGMA journal_mode = WAL");
      wal.Step();
    } catch (const SqliteError& e) {
      std::filesystem::remove(tmp);
      Reject(path, "cannot create it: " + e.reason());
    }
  }  // closed: the WAL is folded in and removed
  if (::link(tmp.c_str(), path.c_str()) != 0 && errno != EEXIST) {
    const int err = errno;
    std::filesystem::remove(tmp);
    Reject(path, std::string("cannot create it: ") + std::strerror(err));
  }
  std::filesystem::remove(tmp);
}

}  // namespace

std::unique_ptr<ResultStore> ResultStore::Open(const std::string& path, Mode mode) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    if (mode == Mode::kExisting) {
      throw std::invalid_argument(fmt::format("no results store at '{}' (made by obspace run)", path));
    }
    CreateStore(path);
  } else if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) == 0 && !ec) {
    Reject(path, "the file is empty (0 bytes), not an obspace store; move it away to start a new store");
  }
  sqlite3* raw = nullptr;
  int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE, nullptr);
  // sqlite3_open_v2 may hand back a handle even when it fails; close it too.
  std::unique_ptr<sqlite3, SqliteCloser> db(raw);
  if (rc != SQLITE_OK) Reject(path, db ? sqlite3_errmsg(db.get()) : sqlite3_errstr(rc));
  sqlite3_extended_result_codes(db.get(), 1);
  sqlite3_busy_timeout(db.get(), kBusyTimeoutMs);
  try {
    // SQLite reads the file lazily: this first look at the schema is where a
    // text file or random bytes fail (SQLITE_NOTADB).
    Exec(db.get(), path, "PRAGMA foreign_keys = ON");
    bool empty = false;
    {
      Stmt count(db.get(), path, "SELECT count(*) FROM sqlite_master");
      empty = count.Step() && count.Int(0) == 0;
    }
    // Nothing changes on disk before the file is known to be ours or empty.
    if (empty) InitializeIfEmpty(db.get(), path);
    Validate(db.get(), path);
    Stmt wal(db.get(), path, "PRAGMA journal_mode = WAL");
    if (wal.Step() && wal.Text(0) != "wal") {
      spdlog::warn(
          "results store '{}': journal mode is '{}', not WAL; readers will block "
          "the writer",
          path, wal.Text(0));
    }
    // In WAL mode FULL also syncs each commit: a finished trial survives power loss.
    Exec(db.get(), path, "PRAGMA synchronous = FULL");
  } catch (const SqliteError& e) {
    // A store locked past the busy timeout is a transient condition, not a bad file.
    if (e.primary_code() == SQLITE_BUSY || e.primary_code() == SQLITE_LOCKED) throw;
    if (e.primary_code() == SQLITE_NOTADB)
      Reject(path, "not an SQLite database (" + e.reason() + ")");
    if (e.primary_code() == SQLITE_CORRUPT)
      Reject(path, "the database is corrupt (" + e.reason() + ")");
    Reject(path, e.reason());
  }
  return std::unique_ptr<ResultStore>(new ResultStore(path, std::move(db)));
}

void ResultStore::PutExperiment(const std::string& name, const std::string& yaml) {
  if (name.empty()) throw std::invalid_argument("experiment name must not be empty");
  Stmt s(db_.get(), path_,
         "INSERT INTO experiments(name, yaml, created) "
         "VALUES (?, ?, strftime('%Y-%m-%dT%H:%M:%fZ', 'now')) "
         "ON CONFLICT(name) DO UPDATE SET yaml = excluded.yaml");
  s.BindText(1, name).BindText(2, yaml).Run();
}

int ResultStore::AddTrials(const std::vector<TrialSpec>& trials) {
  Transaction tx(db_.get(), path_);
  Stmt find(db_.get(), path_,
            "SELECT experiment, task, space, seed, steps FROM trials WHERE id = ?");
  Stmt experiment(db_.get(), path_, "SELECT 1 FROM experiments WHERE name = ?");
  Stmt insert(db_.get(), path_,
              "INSERT INTO trials(id, experiment, task, space, seed, steps, config_yaml, "
              "status, updated) VALUES (?, ?, ?, ?, ?, ?, ?, 'queued', "
              "strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))");
  std::set<std::string> known_experiments;
  int added = 0;
  bool any_key = false;
  for (const TrialSpec& t : trials) any_key = any_key || !t.run_key.empty();
  if (any_key) Exec(db_.get(), path_, kRunKeyTable);
  std::optional<Stmt> key;
  if (any_key) key.emplace(db_.get(), path_, "INSERT OR IGNORE INTO trial_run_keys(trial_id, run_key) VALUES (?, ?)");
  auto record_key = [&](const TrialSpec& t) {
    if (t.run_key.empty()) return;
    key->BindText(1, t.id).BindText(2, t.run_key).Run();
    key->Reset();
  };
  for (const TrialSpec& t : trials) {
    if (t.id.empty()) {
      throw std::invalid_argument(
          fmt::format("trial of experiment '{}' (task '{}', space '{}', seed {}) has an empty id",
                      t.experiment, t.task, t.space, t.seed));
    }
    find.BindText(1, t.id);
    if (find.Step()) {
      // Same id must mean same trial; anything else would silently drop a run.
      const std::string stored = fmt::format(
          "experiment '{}', task '{}', space '{}', seed {}, "
          "steps {}",
          find.Text(0), find.Text(1), find.Text(2), static_cast<uint64_t>(find.Int(3)),
          find.Int(4));
      const std::string given =
          fmt::format("experiment '{}', task '{}', space '{}', seed {}, steps {}", t.experiment,
                      t.task, t.space, t.seed, t.steps);
      if (stored != given) {
        throw std::invalid_argument(
            fmt::format("trial id '{}' is already stored as {}, not {}", t.id, stored, given));
      }
      find.Reset();
      record_key(t);
      continue;
    }
    find.Reset();
    if (!known_experiments.count(t.experiment)) {
      experiment.BindText(1, t.experiment);
      bool found = experiment.Step();
      experiment.Reset();
      if (!found) {
        throw std::invalid_argument(fmt::format(
            "trial '{}' names experiment '{}', which is not in the store (PutExperiment first)",
            t.id, t.experiment));
      }
      known_experiments.insert(t.experiment);
    }
    insert.BindText(1, t.id)
        .BindText(2, t.experiment)
        .BindText(3, t.task)
        .BindText(4, t.space)
        .BindInt(5, static_cast<int64_t>(t.seed))
        .BindInt(6, t.steps)
        .BindText(7, t.config_yaml);
    added += insert.Run();
    insert.Reset();
    record_key(t);
  }
  tx.Commit();
  return added;
}

void ResultStore::MarkRunning(const std::string& id) {
  Stmt s(db_.get(), path_,
         "UPDATE trials SET status = 'running', message = '', attempts = attempts + 1, "
         "updated = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?");
  if (s.BindText(1, id).Run() == 0) {
    throw std::invalid_argument(fmt::format("unknown trial '{}' in results store '{}'", id, path_));
  }
}

void ResultStore::MarkFailed(const std::string& id, const std::string& message) {
  Stmt s(db_.get(), path_,
         "UPDATE trials SET status = 'failed', message = ?, "
         "updated = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?");
  if (s.BindText(1, message).BindText(2, id).Run() == 0) {
    throw std::invalid_argument(fmt::format("unknown trial '{}' in results store '{}'", id, path_));
  }
}

void ResultStore::CompleteTrial(const std::string& id, const std::vector<EpisodeRecord>& episodes,
                                const std::vector<EvalResult>& evals, const Scores& scores,
                                double wall_seconds, const std::string& provenance) {
  Transaction tx(db_.get(), path_);
  Stmt done(db_.get(), path_,
            "UPDATE trials SET status = 'done', message = '', wall_seconds = ?, "
            "updated = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?");
  if (done.BindReal(1, wall_seconds).BindText(2, id).Run() == 0) {
    throw std::invalid_argument(fmt::format("unknown trial '{}' in results store '{}'", id, path_));
  }
  // The program of this completion: a repeat without one leaves no stale row.
  if (!provenance.empty()) {
    Exec(db_.get(), path_, kProvenanceTable);
    Stmt p(db_.get(), path_, "INSERT OR REPLACE INTO trial_provenance(trial_id, provenance) VALUES (?, ?)");
    p.BindText(1, id).BindText(2, provenance).Run();
  } else if (HasTable(db_.get(), path_, "trial_provenance")) {
    Stmt(db_.get(), path_, "DELETE FROM trial_provenance WHERE trial_id = ?").BindText(1, id).Run();
  }
  Stmt(db_.get(), path_, "DELETE FROM episodes WHERE trial_id = ?").BindText(1, id).Run();
  Stmt(db_.get(), path_, "DELETE FROM evaluations WHERE trial_id = ?").BindText(1, id).Run();

  Stmt ep(db_.get(), path_,
          "INSERT INTO episodes(trial_id, idx, step, ret, length, terminated) "
          "VALUES (?, ?, ?, ?, ?, ?)");
  for (size_t i = 0; i < episodes.size(); ++i) {
    const EpisodeRecord& e = episodes[i];
    ep.BindText(1, id)
        .BindInt(2, static_cast<int64_t>(i))
        .BindInt(3, e.step)
        .BindReal(4, e.ret)
        .BindInt(5, e.length)
        .BindInt(6, e.terminated ? 1 : 0)
        .Run();
    ep.Reset();
  }

  Stmt ev(db_.get(), path_,
          "INSERT INTO evaluations(trial_id, step, mean, std, returns) VALUES (?, ?, ?, ?, ?)");
  std::set<int64_t> steps;
  for (const EvalResult& e : evals) {
    if (!steps.insert(e.step).second) {
      throw std::invalid_argument(
          fmt::format("trial '{}' has two evaluations at step {}", id, e.step));
    }
    ev.BindText(1, id)
        .BindInt(2, e.step)
        .BindReal(3, e.mean)
        .BindReal(4, e.std)
        .BindText(5, JoinReturns(e.returns))
        .Run();
    ev.Reset();
  }

  Stmt sc(db_.get(), path_,
          "INSERT OR REPLACE INTO scores(trial_id, all_score, half_score, test_score, episodes) "
          "VALUES (?, ?, ?, ?, ?)");
  sc.BindText(1, id)
      .BindReal(2, scores.all)
      .BindReal(3, scores.half)
      .BindReal(4, scores.test)
      .BindInt(5, scores.episodes)
      .Run();
  tx.Commit();
}

void ResultStore::CopyTrialRecord(const std::string& from, const std::string& to, const std::string& provenance) {
  const std::optional<TrialRow> src = Trial(from);
  if (!src || src->status != TrialStatus::kDone) {
    throw std::invalid_argument(fmt::format("trial '{}' in results store '{}' is {}; only a done trial's record is copied",
                                            from, path_, src ? TrialStatusName(src->status) : "unknown"));
  }
  Transaction tx(db_.get(), path_);
  Stmt done(db_.get(), path_,
            "UPDATE trials SET status = 'done', message = '', wall_seconds = ?, "
            "updated = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?");
  if (done.BindReal(1, src->wall_seconds).BindText(2, to).Run() == 0) {
    throw std::invalid_argument(fmt::format("unknown trial '{}' in results store '{}'", to, path_));
  }
  Exec(db_.get(), path_, kProvenanceTable);
  Stmt(db_.get(), path_, "INSERT OR REPLACE INTO trial_provenance(trial_id, provenance) VALUES (?, ?)")
      .BindText(1, to)
      .BindText(2, provenance)
      .Run();
  for (const char* table : {"episodes", "evaluations", "scores"}) {
    Stmt(db_.get(), path_, fmt::format("DELETE FROM {} WHERE trial_id = ?", table)).BindText(1, to).Run();
  }
  Stmt(db_.get(), path_,
       "INSERT INTO episodes(trial_id, idx, step, ret, length, terminated) "
       "SELECT ?, idx, step, ret, length, terminated FROM episodes WHERE trial_id = ?")
      .BindText(1, to)
      .BindText(2, from)
      .Run();
  Stmt(db_.get(), path_,
       "INSERT INTO evaluations(trial_id, step, mean, std, returns) "
       "SELECT ?, step, mean, std, returns FROM evaluations WHERE trial_id = ?")
      .BindText(1, to)
      .BindText(2, from)
      .Run();
  Stmt(db_.get(), path_,
       "INSERT INTO scores(trial_id, all_score, half_score, test_score, episodes) "
       "SELECT ?, all_score, half_score, test_score, episodes FROM scores WHERE trial_id = ?")
      .BindText(1, to)
      .BindText(2, from)
      .Run();
  tx.Commit();
}

std::vector<TrialRow> ResultStore::DoneTrials(const std::string& task, uint64_t seed, int64_t steps) const {
  Stmt s(db_.get(), path_,
         fmt::format("{} WHERE t.status = 'done' AND t.task = ? AND t.seed = ? AND t.steps = ? ORDER BY t.id",
                     SelectTrials(db_.get(), path_)));
  s.BindText(1, task).BindInt(2, static_cast<int64_t>(seed)).BindInt(3, steps);
  std::vector<TrialRow> out;
  while (s.Step()) out.push_back(ReadTrial(s, path_));
  return out;
}

std::string ResultStore::StoredRunKey(const std::string& id) const {
  if (!HasTable(db_.get(), path_, "trial_run_keys")) return "";
  Stmt s(db_.get(), path_, "SELECT run_key FROM trial_run_keys WHERE trial_id = ?");
  s.BindText(1, id);
  return s.Step() ? s.Text(0) : "";
}

int ResultStore::RequeueRunning() {
  Stmt s(db_.get(), path_,
         "UPDATE trials SET status = 'queued', "
         "updated = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE status = 'running'");
  return s.Run();
}

int ResultStore::DropUnstartedNotIn(const std::string& experiment, const std::set<std::string>& keep) {
  Transaction tx(db_.get(), path_);
  std::vector<std::string> drop;
  {
    Stmt s(db_.get(), path_, "SELECT id FROM trials WHERE experiment = ? AND status = 'queued' AND attempts = 0");
    s.BindText(1, experiment);
    while (s.Step()) {
      std::string id = s.Text(0);
      if (!keep.count(id)) drop.push_back(std::move(id));
    }
  }
  // Foreign keys are on: a dropped trial's run key goes with it.
  Stmt del(db_.get(), path_, "DELETE FROM trials WHERE id = ? AND status = 'queued' AND attempts = 0");
  for (const std::string& id : drop) {
    del.BindText(1, id).Run();
    del.Reset();
  }
  tx.Commit();
  return static_cast<int>(drop.size());
}

std::vector<TrialRow> ResultStore::Trials(const std::string& experiment) const {
  Stmt s(db_.get(), path_,
         fmt::format("{} WHERE t.experiment = ? ORDER BY {}", SelectTrials(db_.get(), path_), kTrialOrder));
  s.BindText(1, experiment);
  std::vector<TrialRow> out;
  while (s.Step()) out.push_back(ReadTrial(s, path_));
  return out;
}

std::optional<TrialRow> ResultStore::Trial(const std::string& id) const {
  Stmt s(db_.get(), path_, SelectTrials(db_.get(), path_) + " WHERE t.id = ?");
  s.BindText(1, id);
  if (!s.Step()) return std::nullopt;
  return ReadTrial(s, path_);
}

std::vector<EvalPoint> ResultStore::Evaluations(const std::string& id) const {
  Stmt s(db_.get(), path_,
         "SELECT step, mean, std FROM evaluations WHERE trial_id = ? ORDER BY step");
  s.BindText(1, id);
  std::vector<EvalPoint> out;
  while (s.Step()) out.push_back(EvalPoint{s.Int(0), s.Real(1), s.Real(2)});
  return out;
}

std::vector<EpisodeRecord> ResultStore::Episodes(const std::string& id) const {
  Stmt s(db_.get(), path_,
         "SELECT step, ret, length, terminated FROM episodes WHERE trial_id = ? ORDER BY idx");
  s.BindText(1, id);
  std::vector<EpisodeRecord> out;
  while (s.Step()) out.push_back(EpisodeRecord{s.Int(0), s.Real(1), s.Int(2), s.Int(3) != 0});
  return out;
}

std::optional<Scores> ResultStore::TrialScores(const std::string& id) const {
  Stmt s(db_.get(), path_,
         "SELECT all_score, half_score, test_score, episodes FROM scores WHERE trial_id = ?");
  s.BindText(1, id);
  if (!s.Step()) return std::nullopt;
  return Scores{s.Real(0), s.Real(1), s.Real(2), s.Int(3)};
}

void ResultStore::ExportCsv(const std::string& experiment, const std::string& dir) const {
  // One read snapshot, so the three files agree while the writer goes on.
  Transaction tx(db_.get(), path_, "BEGIN");
  {
    Stmt s(db_.get(), path_, "SELECT name FROM experiments ORDER BY name");
    std::string known;
    bool found = false;
    while (s.Step()) {
      found = found || s.Text(0) == experiment;
      known += (known.empty() ? "" : ", ") + s.Text(0);
    }
    if (!found) {
      throw std::invalid_argument(
          fmt::format("unknown experiment '{}' in results store '{}' "
                      "(known: {})",
                      experiment, path_, known.empty() ? "none" : known));
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create '{}': {}", dir, ec.message()));
  const std::filesystem::path out(dir);

  const bool has_provenance = HasTable(db_.get(), path_, "trial_provenance");
  Stmt trials(db_.get(), path_,
              fmt::format("SELECT t.id, t.experiment, t.task, t.space, t.seed, t.steps, "
                          "t.status, t.attempts, t.wall_seconds, t.message, s.all_score, "
                          "s.half_score, s.test_score, s.episodes, {} "
                          "FROM trials t LEFT JOIN scores s ON s.trial_id = t.id {} "
                          "WHERE t.experiment = ? ORDER BY {}",
                          has_provenance ? "coalesce(p.provenance, '')" : "''",
                          has_provenance ? "LEFT JOIN trial_provenance p ON p.trial_id = t.id" : "", kTrialOrder));
  trials.BindText(1, experiment);
  WriteCsv(out / "trials.csv",
           "trial_id,experiment,task,space,seed,steps,status,attempts,wall_seconds,message,"
           "all_score,half_score,test_score,episodes,provenance",
           trials, 4);

  Stmt evals(db_.get(), path_,
             fmt::format("SELECT t.id, t.task, t.space, t.seed, e.step, e.mean, e.std, e.returns "
                         "FROM evaluations e JOIN trials t ON t.id = e.trial_id "
                         "WHERE t.experiment = ? ORDER BY {}, e.step",
                         kTrialOrder));
  evals.BindText(1, experiment);
  WriteCsv(out / "evaluations.csv", "trial_id,task,space,seed,step,mean,std,returns", evals, 3);

  Stmt eps(db_.get(), path_,
           fmt::format("SELECT t.id, t.task, t.space, t.seed, e.step, e.ret, e.length, "
                       "e.terminated FROM episodes e JOIN trials t ON t.id = e.trial_id "
                       "WHERE t.experiment = ? ORDER BY {}, e.idx",
                       kTrialOrder));
  eps.BindText(1, experiment);
  WriteCsv(out / "episodes.csv", "trial_id,task,space,seed,step,return,length,terminated", eps, 3);
  tx.Commit();
}

}  // namespace obspace
