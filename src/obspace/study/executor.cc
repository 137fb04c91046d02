#include "obspace/study/executor.h"

#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "obspace/study/store.h"
#include "obspace/study/trial_runner.h"
#include "obspace/util/files.h"
#include "obspace/util/process.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string FormatDuration(double s) {
  if (s < 0 || s > 1e8) return "?";
  const int64_t t = static_cast<int64_t>(s);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

struct Running {
  const Trial* trial;
  double start;
  int64_t start_step;
};

// Live overview: done / running / queued, aggregate steps/s, ETA.
class Overview {
 public:
  Overview(const std::string& name, bool quiet) : name_(name), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  void Show(int done, int total, int running, int queued, int failed, double sps, double remaining_steps, bool force) {
    if (quiet_) return;
    const double now = Now();
    if (!force && now - last_ < (tty_ ? 1.0 : 15.0)) return;
    last_ = now;
    const std::string line =
        fmt::format("[{}] done {}/{} | running {} | queued {} | failed {} | {:.0f} steps/s | ETA {}", name_, done, total,
                    running, queued, failed, sps, sps > 0 ? FormatDuration(remaining_steps / sps) : "?");
    if (tty_) {
      std::fprintf(stderr, "\r%s\033[K", line.c_str());
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
  }
  void Print(const std::string& msg) {
    if (quiet_) return;
    if (tty_) std::fprintf(stderr, "\r\033[K");
    std::fprintf(stderr, "%s\n", msg.c_str());
    last_ = 0.0;
  }
  void End() {
    if (!quiet_ && tty_) std::fputc('\n', stderr);
  }

 private:
  std::string name_;
  bool quiet_, tty_;
  double last_ = 0.0;
};

}  // namespace

std::string StorePath(const std::string& exp_dir) { return exp_dir + "/store.sqlite"; }
std::string TrialDir(const std::string& exp_dir, const std::string& id) { return exp_dir + "/trials/" + id; }

pid_t SpawnTrial(const RunOptions& opt, const Trial& t) {
  const std::string dir = TrialDir(opt.exp_dir, t.id);
  fs::create_directories(dir);
  WriteFileAtomic(dir + "/trial.yaml", t.config_yaml);
  fs::remove(dir + "/outcome.txt");
  return SpawnBoundChild(opt.self_exe, {"obspace", "trial", "--exp-dir", opt.exp_dir, "--id", t.id},
                         dir + "/trial.log");
}

std::vector<const Trial*> PrepareRun(const Experiment& exp, ResultStore& store, RunSummary& sum) {
  std::vector<TrialSpec> specs;
  for (const Trial& t : exp.trials) {
    specs.push_back(TrialSpec{t.id, exp.name, t.config.task, t.label.empty() ? t.config.space : t.label, t.config.seed, t.config.total_steps,
                              t.config_yaml});
  }
  store.PutExperiment(exp.name, exp.source_yaml);
  store.AddTrials(specs);
  store.RequeueRunning();  // trials of a killed run go back to the queue
  sum.total = static_cast<int>(exp.trials.size());
  std::vector<const Trial*> queue;
  for (const Trial& t : exp.trials) {
    const auto row = store.Trial(t.id);
    if (row && row->status == TrialStatus::kDone) {
      ++sum.already_done;
    } else {
      queue.push_back(&t);
    }
  }
  return queue;
}

RunSummary RunLocal(const Experiment& exp, const RunOptions& opt) {
  fs::create_directories(opt.exp_dir);
  auto store = ResultStore::Open(StorePath(opt.exp_dir));
  RunSummary sum;
  const std::vector<const Trial*> queue = PrepareRun(exp, *store, sum);
  const int jobs = opt.jobs > 0 ? opt.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::map<pid_t, Running> running;
  Overview view(exp.name, opt.quiet);
  size_t next = 0;
  double remaining_steps = 0.0;
  for (const Trial* t : queue) remaining_steps += static_cast<double>(t->config.total_steps);
  while (next < queue.size() || !running.empty()) {
    while (static_cast<int>(running.size()) < jobs && next < queue.size()) {
      const Trial* t = queue[next++];
      store->MarkRunning(t->id);
      const int64_t resumed = ReadTrialProgress(TrialDir(opt.exp_dir, t->id));
      const pid_t pid = SpawnTrial(opt, *t);
      running[pid] = Running{t, Now(), resumed};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const Running r = running[pid];
      running.erase(pid);
      const std::string dir = TrialDir(opt.exp_dir, r.trial->id);
      const std::string tag = fmt::format("{} {} seed {}", r.trial->config.task, r.trial->config.space, r.trial->config.seed);
      std::string why;
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(dir + "/outcome.txt")) {
        try {
          const TrialOutcome o = DeserializeOutcome(ReadTextFile(dir + "/outcome.txt"));
          if (o.ok) {
            store->CompleteTrial(o.id, o.episodes, o.evals, o.scores, o.wall_seconds);
            ++sum.completed;
            view.Print(fmt::format("done {} ({}): test {:.1f}, half {:.1f} in {}", r.trial->id, tag, o.scores.test,
                                   o.scores.half, FormatDuration(o.wall_seconds)));
          } else {
            why = o.message;
          }
        } catch (const std::exception& e) {
          why = e.what();
        }
      } else if (WIFSIGNALED(status)) {
        why = fmt::format("killed by signal {}", WTERMSIG(status));
      } else {
        why = fmt::format("exited with code {} (see {}/trial.log)", WEXITSTATUS(status), dir);
      }
      if (!why.empty()) {
        store->MarkFailed(r.trial->id, why);
        ++sum.failed;
        view.Print(fmt::format("FAILED {} ({}): {}", r.trial->id, tag, why));
      }
      remaining_steps -= static_cast<double>(r.trial->config.total_steps - r.start_step);
      continue;
    }
    // Aggregate speed of the running trials from their progress files.
    double sps = 0.0, running_remaining = 0.0;
    for (const auto& [p, r] : running) {
      const int64_t step = ReadTrialProgress(TrialDir(opt.exp_dir, r.trial->id));
      const double el = Now() - r.start;
      if (el > 1.0 && step > r.start_step) sps += (step - r.start_step) / el;
      running_remaining += static_cast<double>(std::max<int64_t>(0, step - r.start_step));
    }
    view.Show(sum.already_done + sum.completed, sum.total, static_cast<int>(running.size()),
              static_cast<int>(queue.size() - next), sum.failed, sps, remaining_steps - running_remaining, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  view.Show(sum.already_done + sum.completed, sum.total, 0, 0, sum.failed, 0.0, 0.0, true);
  view.End();
  return sum;
}

int RunTrialChild(const std::string& exp_dir, const std::string& id) {
  const std::string dir = TrialDir(exp_dir, id);
  const std::string yaml = ReadTextFile(dir + "/trial.yaml");
  if (yaml.empty()) {
    std::fprintf(stderr, "obspace: error: no trial.yaml in '%s'\n", dir.c_str());
    return 2;
  }
  const TrainConfig cfg = FromYaml(yaml);
  const TrialOutcome o = RunTrial(id, cfg, dir);
  WriteFileAtomic(dir + "/outcome.txt", SerializeOutcome(o));
  if (!o.ok) std::fprintf(stderr, "obspace: error: %s\n", o.message.c_str());
  return o.ok ? 0 : 1;
}

}  // namespace obspace
