#include "obspace/study/stage_context.h"

#include <fmt/core.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <thread>

#include "obspace/study/trial_runner.h"
#include "obspace/util/files.h"
#include "obspace/util/process.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

class LocalStageExecutor final : public StageExecutor {
 public:
  explicit LocalStageExecutor(const RunOptions& opt)
      : opt_(opt), slots_(opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))) {}
  int slots() const override { return slots_; }
  TrialOutcome RunCandidate(const Trial& t) override {
    const std::string dir = TrialDir(opt_.exp_dir, t.id);
    const pid_t pid = SpawnTrial(opt_, t);
    TrialOutcome o;
    o.id = t.id;
    o.message = WaitChild(pid, dir + "/trial.log");
    if (!o.message.empty()) return o;
    try {
      return DeserializeOutcome(ReadTextFile(dir + "/outcome.txt"));
    } catch (const std::exception& e) {
      o.message = e.what();
      return o;
    }
  }
  std::string RunProbe(const std::string& dir) override {
    const pid_t pid = SpawnBoundChild(opt_.self_exe, {"obspace", "probe-job", "--dir", dir}, dir + "/probe.log");
    return WaitChild(pid, dir + "/probe.log");
  }

 private:
  RunOptions opt_;
  int slots_;
};

}  // namespace

std::unique_ptr<StageExecutor> MakeLocalStageExecutor(const RunOptions& opt) {
  return std::make_unique<LocalStageExecutor>(opt);
}

std::string WaitChild(pid_t pid, const std::string& log) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return "waitpid failed";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFSIGNALED(status)) return fmt::format("killed by signal {}", WTERMSIG(status));
  return fmt::format("exited with code {} (see {})", WEXITSTATUS(status), log);
}

void UseExecutor(StageContext& ctx, StageExecutor* exec) {
  if (exec == nullptr) {
    ctx.owned_exec = MakeLocalStageExecutor(ctx.opt);
    exec = ctx.owned_exec.get();
  }
  ctx.exec = exec;
  ctx.slots = std::make_unique<Slots>(std::max(1, exec->slots()));
}

std::string ProbeRequest(TrainConfig& cfg, double dropout, const ProbeOptions& popt) {
  cfg.sac.learning_starts = std::min(cfg.sac.learning_starts, cfg.total_steps);
  cfg.sac.dropout = dropout;
  cfg.test_episodes = 0;
  cfg.eval_freq = 0;
  cfg.checkpoint_freq = 0;
  Validate(cfg);
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "config" << YAML::Value << YAML::Literal << IdentityText(cfg) << YAML::Key
    << "episodes" << YAML::Value << popt.episodes << YAML::Key << "threshold" << YAML::Value
    << fmt::format("{:.17g}", popt.threshold) << YAML::Key << "per_dimension" << YAML::Value << popt.per_dimension;
  // Only when there is one, so the ids of probes without it stay as they were.
  if (popt.corruption) e << YAML::Key << "corruption" << YAML::Value << CorruptionText(*popt.corruption);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

// Algorithm 2 on cfg.space as a child process of the pool (or its stored
// result): trains cfg.total_steps with input dropout, then tests.
ProbeResult RunProbeRequest(StageContext& ctx, TrainConfig cfg, double dropout, const ProbeOptions& popt,
                            const std::string& tag) {
  const int64_t checkpoint_freq = cfg.checkpoint_freq;  // the request normalizes it out
  const std::string request = ProbeRequest(cfg, dropout, popt);
  const std::string dir = ctx.opt.exp_dir + "/probes/" + TrialId(request);
  const std::string result = dir + "/probe_result.yaml";
  // Another search probing the same policy: wait for it, then read its result
  // (a failed probe is tried again by the next search that needs it).
  while (!fs::exists(result)) {
    SlotGuard slot(*ctx.slots, 0);
    if (fs::exists(result)) break;
    if (!ctx.claims.TryAcquire(dir)) {
      slot.Release();
      ctx.claims.WaitFree(dir);
      continue;
    }
    const ClaimGuard claim(ctx.claims, dir);
    if (fs::exists(result)) break;
    MakeDirInside(ctx.opt.exp_dir, dir);
    // How often the child checkpoints changes no number: not in the request's hash.
    WriteFileAtomic(dir + "/probe.yaml", request + fmt::format("checkpoint_freq: {}\n", checkpoint_freq));
    ctx.Print(fmt::format("[{}]   probe of {} (dropout {}, {} steps)", tag, cfg.space.ToString(), dropout, cfg.total_steps));
    const std::string why = ctx.exec->RunProbe(dir);
    if (!why.empty() || !fs::exists(result)) {
      throw std::runtime_error(fmt::format("probe of '{}' failed: {}", cfg.space.ToString(), why.empty() ? "no result" : why));
    }
    ++ctx.probes;
  }
  return ReadProbeResult(result);
}

}  // namespace obspace
