#include "obspace/rl/run.h"

#include <fmt/core.h>

#include <cstdio>
#include <filesystem>

#include "obspace/rl/sac_archive.h"
#include "obspace/util/files.h"
#include "obspace/util/provenance.h"
#include "obspace/util/tensor_archive.h"

namespace obspace {

std::unique_ptr<SacLearner> OpenRun(const std::string& label, const TrainConfig& config, const std::string& run_dir,
                                    std::shared_ptr<const TaskModel> task) {
  std::filesystem::create_directories(run_dir);
  auto learner = std::make_unique<SacLearner>(config, run_dir, task);
  const std::string ckpt = run_dir + "/checkpoint.ckpt";
  if (!std::filesystem::exists(ckpt) && std::filesystem::exists(run_dir + "/checkpoint.pt")) {
    std::fprintf(stderr, "%s: %s/checkpoint.pt is a LibTorch checkpoint of an older obspace, which this version "
                 "does not read; it is kept and the run starts from step 0\n", label.c_str(), run_dir.c_str());
  }
  if (!std::filesystem::exists(ckpt)) return learner;
  try {
    learner->LoadCheckpoint(ckpt);
  } catch (const UnreadableCheckpoint& e) {
    // A torn checkpoint would fail every rerun: keep it, start over.
    learner.reset();  // one replay buffer in memory at a time
    const std::string aside = SetAsideCheckpoint(ckpt);
    std::fprintf(stderr, "%s: %s; moved it to %s and restarting from step 0\n", label.c_str(), e.what(),
                 aside.c_str());
    return std::make_unique<SacLearner>(config, run_dir, task);
  }
  std::fprintf(stderr, "%s: resuming from checkpoint at step %lld\n", label.c_str(),
               static_cast<long long>(learner->steps_done()));
  return learner;
}

Scores FinishRun(SacLearner& learner) {
  const Scores s = learner.ComputeScores();
  const std::string& dir = learner.run_dir();
  if (dir.empty()) return s;
  WriteFileAtomic(dir + "/scores.yaml", fmt::format("steps: {}\nepisodes: {}\nall: {:.6g}\nhalf: {:.6g}\ntest: {:.6g}\n",
                                                    learner.steps_done(), s.episodes, s.all, s.half, s.test));
  // The policy: the backend's state and the config (no replay buffer).
  TensorArchive ar("policy");
  PutBackend(ar, learner.backend());
  ar.PutText("config", ToYaml(learner.config()));
  ar.PutText("provenance", ProvenanceYaml(CurrentProvenance()));
  ar.PutText("provenance_record", learner.ProvenanceRecordLine());  // every build that trained it
  WriteFileAtomic(dir + "/policy.ckpt", ar.Serialize());
  return s;
}

}  // namespace obspace
