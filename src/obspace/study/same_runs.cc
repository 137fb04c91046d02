#include "obspace/study/same_runs.h"

#include <cmath>
#include <exception>
#include <filesystem>

#include "obspace/rl/gemm.h"
#include "obspace/study/executor.h"
#include "obspace/study/experiment.h"
#include "obspace/study/store.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/files.h"
#include "obspace/util/provenance.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

const std::string kSameRunPrefix = "same run as trial ";

// What of a provenance record decides the numbers a config gives: MuJoCo and
// the BLAS kernels, the same for every program of a resumed run ("" when a
// program names neither, or two differ: never a match).
std::string Numerics(const std::string& provenance) {
  const std::vector<std::string> lines = ProvenanceLines(provenance);
  std::string numerics;
  for (const std::string& line : lines) {
    const size_t mj = line.find("; MuJoCo ");
    const std::string blas = ProvenanceBlas(line);
    if (mj == std::string::npos || blas.empty() || blas == "unknown") return "";
    // MuJoCo's part, then the BLAS as ProvenanceBlas normalizes it (lines of
    // 9a75c15 named the library twice).
    const size_t end = line.find("; ", mj + 2);
    const std::string n = line.substr(mj + 2, end == std::string::npos ? std::string::npos : end - mj - 2) + "; " + blas;
    if (!numerics.empty() && n != numerics) return "";
    numerics = n;
  }
  return numerics;
}

// The source folder's run files as hard links in `to` (copies where the file
// system has none); the files of the spawned process (its trial.yaml, log,
// outcome, progress, config) stay the source's own. Best effort: the record
// is in the store already, and a folder that cannot be linked only lacks
// the files (a later stage that needs the policy says so).
void LinkRunFiles(const std::string& from, const std::string& to, const std::string& from_id) {
  std::error_code ec;
  fs::create_directories(to, ec);
  int linked = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(from, ec)) {
    const std::string name = e.path().filename().string();
    std::error_code fe;
    if (!e.is_regular_file(fe) || name == "trial.yaml" || name == "trial.log" || name == "outcome.txt" ||
        name == "progress" || name == "config.yaml" || name == "same_run.txt") {
      continue;
    }
    const fs::path dst = fs::path(to) / name;
    fs::remove(dst, fe);
    fs::create_hard_link(e.path(), dst, fe);
    if (fe) fs::copy_file(e.path(), dst, fs::copy_options::overwrite_existing, fe);
    linked += fe ? 0 : 1;
  }
  try {
    WriteFileAtomic(to + "/same_run.txt", kSameRunPrefix + from_id +
                                              (linked > 0 ? " (its run files are linked here)\n"
                                                          : " (its run folder was not here: no files linked)\n"));
  } catch (const std::exception&) {
  }
}

}  // namespace

bool StopsEarly(const TrainConfig& cfg, const std::vector<EpisodeRecord>& episodes) {
  for (const auto& [step, limit] : cfg.stop_below) {
    // NaN (no episode ended by then) never compares below: no stop, as in training.
    if (step < cfg.total_steps && RunningMeanReturn(episodes, step) < limit) return true;
  }
  return false;
}

std::optional<std::string> SameRunDone(const ResultStore& store, const std::string& id, const TrainConfig& want) {
  const std::string key = TrialId(RunKey(want));
  // The numerics `want` gets here: the program's, then its GEMM kernel's.
  const std::string engine = GemmProvenance(want.sac.backend, want.sac.gemm, want.sac.precision);
  const std::string numerics = Numerics(ProvenanceLine(CurrentProvenance()) + (engine.empty() ? "" : "; " + engine));
  if (numerics.empty()) return std::nullopt;
  for (const TrialRow& row : store.DoneTrials(want.task, want.seed, want.total_steps)) {
    if (row.spec.id == id || Numerics(row.provenance) != numerics) continue;
    TrainConfig have;
    try {
      have = FromYaml(row.spec.config_yaml);
    } catch (const std::exception&) {
      continue;  // a config this build no longer reads is no match
    }
    // The key it was registered with; without one a built-in task's key
    // follows from the config, a task file's does not (its file may have
    // changed since).
    std::string have_key = store.StoredRunKey(row.spec.id);
    if (have_key.empty() && !IsTaskFilePath(have.task)) have_key = TrialId(RunKey(have));
    if (have_key != key) continue;
    if (have.stop_below.empty() && want.stop_below.empty()) return row.spec.id;
    const std::vector<EpisodeRecord> episodes = store.Episodes(row.spec.id);
    if (!StopsEarly(have, episodes) && !StopsEarly(want, episodes)) return row.spec.id;
  }
  return std::nullopt;
}

std::optional<std::string> TakeSameRun(ResultStore& store, const std::string& id, const TrainConfig& want,
                                       const std::string& exp_dir) {
  const std::optional<std::string> from = SameRunDone(store, id, want);
  if (!from) return std::nullopt;
  // The record first: a folder with the source's checkpoint but a queued
  // trial would resume at the end under this process's name.
  store.CopyTrialRecord(*from, id, SameRunProvenance(*from, store.Trial(*from)->provenance));
  if (!exp_dir.empty()) LinkRunFiles(TrialDir(exp_dir, *from), TrialDir(exp_dir, id), *from);
  return from;
}

std::string SameRunProvenance(const std::string& from, const std::string& source_provenance) {
  // A copy's copy names the trial that trained it.
  if (source_provenance.rfind(kSameRunPrefix, 0) == 0) return source_provenance;
  return kSameRunPrefix + from + "; " + source_provenance;
}

}  // namespace obspace
