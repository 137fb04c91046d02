#include "obspace/study/same_runs.h"

#include <cmath>
#include <exception>
#include <filesystem>

#include "obspace/study/executor.h"
#include "obspace/study/store.h"
#include "obspace/util/files.h"
#include "obspace/util/provenance.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

const std::string kSameRunPrefix = "same run as trial ";

// The source folder's run files as hard links in `to` (copies where the file
// system has none); the files of the spawned process (its trial.yaml, log,
// outcome, progress, config) stay the source's own.
void LinkRunFiles(const std::string& from, const std::string& to, const std::string& from_id) {
  fs::create_directories(to);
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(from, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name == "trial.yaml" || name == "trial.log" || name == "outcome.txt" ||
        name == "progress" || name == "config.yaml" || name == "same_run.txt") {
      continue;
    }
    const fs::path dst = fs::path(to) / name;
    fs::remove(dst);
    std::error_code link_ec;
    fs::create_hard_link(e.path(), dst, link_ec);
    if (link_ec) fs::copy_file(e.path(), dst, fs::copy_options::overwrite_existing);
  }
  WriteFileAtomic(to + "/same_run.txt", "same run as trial " + from_id + " (its run files are linked here)\n");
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
  const std::string key = RunKey(want);
  const std::string blas = ProvenanceBlas(ProvenanceLine(CurrentProvenance()));
  for (const TrialRow& row : store.DoneTrials(want.task, want.seed, want.total_steps)) {
    if (row.spec.id == id || ProvenanceBlas(row.provenance) != blas) continue;
    TrainConfig have;
    try {
      have = FromYaml(row.spec.config_yaml);
    } catch (const std::exception&) {
      continue;  // a config this build no longer reads is no match
    }
    if (RunKey(have) != key) continue;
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
  if (!exp_dir.empty()) LinkRunFiles(TrialDir(exp_dir, *from), TrialDir(exp_dir, id), *from);
  store.CopyTrialRecord(*from, id, SameRunProvenance(*from, store.Trial(*from)->provenance));
  return from;
}

std::string SameRunProvenance(const std::string& from, const std::string& source_provenance) {
  // A copy's copy names the trial that trained it.
  if (source_provenance.rfind(kSameRunPrefix, 0) == 0) return source_provenance;
  return kSameRunPrefix + from + "; " + source_provenance;
}

}  // namespace obspace
