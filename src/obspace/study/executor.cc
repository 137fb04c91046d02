#include "obspace/study/executor.h"

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "obspace/rl/lockstep.h"
#include "obspace/study/experiment.h"
#include "obspace/study/same_runs.h"
#include "obspace/study/store.h"
#include "obspace/study/trial_runner.h"
#include "obspace/util/files.h"
#include "obspace/util/process.h"
#include "obspace/util/provenance.h"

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
  std::vector<const Trial*> trials;  // one, or a lockstep group
  std::vector<int64_t> start_step;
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

pid_t SpawnTrial(const RunOptions& opt, const Trial& t) { return SpawnTrialGroup(opt, {&t}); }

pid_t SpawnTrialGroup(const RunOptions& opt, const std::vector<const Trial*>& group) {
  std::vector<std::string> args = {"obspace", "trial", "--exp-dir", opt.exp_dir};
  for (const Trial* t : group) {
    const std::string dir = TrialDir(opt.exp_dir, t->id);
    MakeDirInside(opt.exp_dir, dir);
    WriteFileAtomic(dir + "/trial.yaml", t->config_yaml);
    fs::remove(dir + "/outcome.txt");
    args.push_back("--id");
    args.push_back(t->id);
  }
  return SpawnBoundChild(opt.self_exe, args, TrialDir(opt.exp_dir, group.front()->id) + "/trial.log");
}

std::vector<std::vector<const Trial*>> LockstepGroups(const std::vector<const Trial*>& queue, int lockstep, int jobs) {
  std::vector<std::vector<const Trial*>> groups;
  const size_t n = queue.size();
  const size_t slots = static_cast<size_t>(std::max(1, jobs)), most = static_cast<size_t>(std::max(1, lockstep));
  // Group size: at most `lockstep`, and balanced over the slots: the fewest
  // waves of `slots` groups that hold the queue, then the smallest groups that
  // fill those waves (12 trials, 2 slots, lockstep 4: 2 waves of 2 groups of
  // 3, not 3 groups of 4 with one slot idle for the last).
  const size_t waves = std::max<size_t>(1, (n + slots * most - 1) / (slots * most));
  const size_t size = std::max<size_t>(1, (n + slots * waves - 1) / (slots * waves));
  std::vector<bool> taken(n, false);
  for (size_t i = 0; i < n; ++i) {
    if (taken[i]) continue;
    taken[i] = true;
    groups.push_back({queue[i]});
    for (size_t j = i + 1; j < n && groups.back().size() < size; ++j) {
      if (!taken[j] && LockstepCompatible(queue[i]->config, queue[j]->config)) {
        taken[j] = true;
        groups.back().push_back(queue[j]);
      }
    }
  }
  return groups;
}

void WarnIfOtherBlas(const ResultStore& store, const std::string& experiment) {
  std::vector<std::string> provenance;
  for (const TrialRow& row : store.Trials(experiment))
    if (row.status == TrialStatus::kDone) provenance.push_back(row.provenance);
  // Compared as the records say it (ProvenanceLine's form).
  const std::string warning = BlasMismatchWarning(provenance, ProvenanceBlas(ProvenanceLine(CurrentProvenance())));
  if (!warning.empty()) spdlog::warn("{}: {}", experiment, warning);
}

std::vector<const Trial*> PrepareRun(const Experiment& exp, ResultStore& store, RunSummary& sum,
                                     const std::string& exp_dir, SameRunFollowers* followers) {
  std::vector<TrialSpec> specs;
  for (const Trial& t : exp.trials) {
    specs.push_back(TrialSpec{t.id, exp.name, t.config.task, t.SpaceLabel(), t.config.seed, t.config.total_steps,
                              t.config_yaml, TrialId(RunKey(t.config))});
  }
  store.PutExperiment(exp.name, exp.source_yaml);
  store.AddTrials(specs);
  store.RequeueRunning();  // trials of a killed run go back to the queue
  // An edited file: what its earlier version queued and it no longer lists,
  // if never started, leaves the store (and the exports and report with it).
  std::set<std::string> listed;
  for (const TrialSpec& t : specs) listed.insert(t.id);
  if (const int dropped = store.DropUnstartedNotIn(exp.name, listed); dropped > 0) {
    spdlog::info("{}: {} queued trial(s) that the experiment file no longer lists, never started, removed from the store",
                 exp.name, dropped);
  }
  sum.total = static_cast<int>(exp.trials.size());
  WarnIfOtherBlas(store, exp.name);
  std::vector<const Trial*> queue;
  std::map<std::string, std::string> first_of_run;  // RunKey -> the queued trial that trains it
  for (const Trial& t : exp.trials) {
    const auto row = store.Trial(t.id);
    if (row && row->status == TrialStatus::kDone) {
      ++sum.already_done;
    } else if (const std::optional<std::string> from = TakeSameRun(store, t.id, t.config, exp_dir)) {
      ++sum.completed;
      ++sum.same_run;
      spdlog::info("{}: trial {} ({} seed {}) is the same run as trial {}: its record taken", exp.name, t.id,
                   t.SpaceLabel(), t.config.seed, *from);
    } else if (!followers) {
      queue.push_back(&t);
    } else {
      const auto [it, first] = first_of_run.emplace(RunKey(t.config), t.id);
      if (first) {
        queue.push_back(&t);
      } else {
        (*followers)[it->second].push_back(&t);
      }
    }
  }
  return queue;
}

std::vector<const Trial*> SettleFollowers(ResultStore& store, const std::string& exp_dir, const std::string& id,
                                          SameRunFollowers& followers,
                                          RunSummary& sum, const std::function<void(const std::string&)>& print) {
  const auto it = followers.find(id);
  if (it == followers.end()) return {};
  std::vector<const Trial*> left;
  for (const Trial* f : it->second) {
    if (const std::optional<std::string> from = TakeSameRun(store, f->id, f->config, exp_dir)) {
      ++sum.completed;
      ++sum.same_run;
      print(fmt::format("done {} ({} {} seed {}): the same run as trial {}, its record taken", f->id, f->config.task,
                        f->SpaceLabel(), f->config.seed, *from));
    } else {
      left.push_back(f);
    }
  }
  followers.erase(it);
  if (left.empty()) return {};
  // It failed: the first of the others trains, the rest wait for that one.
  if (left.size() > 1) followers[left.front()->id].assign(left.begin() + 1, left.end());
  return {left.front()};
}

int FailFollowers(ResultStore& store, SameRunFollowers& followers, RunSummary& sum) {
  int n = 0;
  for (const auto& [id, waiting] : followers) {
    for (const Trial* f : waiting) {
      store.MarkFailed(f->id, fmt::format("its same run, trial {}, left no outcome; run again", id));
      ++n;
    }
  }
  followers.clear();
  sum.failed += n;
  return n;
}

RunSummary RunLocal(const Experiment& exp, const RunOptions& opt) {
  fs::create_directories(opt.exp_dir);
  auto store = ResultStore::Open(StorePath(opt.exp_dir));
  RunSummary sum;
  SameRunFollowers followers;
  const std::vector<const Trial*> queue = PrepareRun(exp, *store, sum, opt.exp_dir, &followers);
  const int jobs = opt.jobs > 0 ? opt.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::vector<const Trial*>> groups = LockstepGroups(queue, opt.lockstep, jobs);
  std::map<pid_t, Running> running;
  Overview view(exp.name, opt.quiet);
  size_t next = 0;
  double remaining_steps = 0.0;
  for (const Trial* t : queue) remaining_steps += static_cast<double>(t->config.total_steps);
  // Steps trained by this invocation in trials that have ended: with the
  // running trials' progress, the rate of the whole pool since it started
  // (short trials end between two looks at their progress files).
  double finished_steps = 0.0;
  const double pool_start = Now();
  while (next < groups.size() || !running.empty()) {
    while (static_cast<int>(running.size()) < jobs && next < groups.size()) {
      const std::vector<const Trial*>& g = groups[next++];
      Running r{g, {}};
      for (const Trial* t : g) {
        store->MarkRunning(t->id);
        r.start_step.push_back(ReadTrialProgress(TrialDir(opt.exp_dir, t->id)));
      }
      running[SpawnTrialGroup(opt, g)] = std::move(r);
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const Running r = std::move(running[pid]);
      running.erase(pid);
      for (size_t k = 0; k < r.trials.size(); ++k) {
        const Trial* t = r.trials[k];
        const std::string dir = TrialDir(opt.exp_dir, t->id);
        const std::string tag = fmt::format("{} {} seed {}", t->config.task, t->SpaceLabel(), t->config.seed);
        std::string why;
        // A group's child exits 1 when any member failed; each member's own
        // outcome file says which.
        const bool exited = WIFEXITED(status) && (WEXITSTATUS(status) == 0 || r.trials.size() > 1);
        if (exited && fs::exists(dir + "/outcome.txt")) {
          try {
            const TrialOutcome o = DeserializeOutcome(ReadTextFile(dir + "/outcome.txt"));
            if (o.ok) {
              store->CompleteTrial(o.id, o.episodes, o.evals, o.scores, o.wall_seconds, o.provenance);
              ++sum.completed;
              view.Print(fmt::format("done {} ({}): test {:.1f}, half {:.1f} in {}", t->id, tag, o.scores.test,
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
          why = fmt::format("exited with code {} (see {}/trial.log)", WEXITSTATUS(status),
                            TrialDir(opt.exp_dir, r.trials.front()->id));
        }
        if (!why.empty()) {
          store->MarkFailed(t->id, why);
          ++sum.failed;
          view.Print(fmt::format("FAILED {} ({}): {}", t->id, tag, why));
        }
        remaining_steps -= static_cast<double>(t->config.total_steps - r.start_step[k]);
        finished_steps += static_cast<double>(t->config.total_steps - r.start_step[k]);
        // Trials of the same run take its record, or train after all (it failed).
        const auto print = [&](const std::string& line) { view.Print(line); };
        for (const Trial* f : SettleFollowers(*store, opt.exp_dir, t->id, followers, sum, print)) {
          groups.push_back({f});
          remaining_steps += static_cast<double>(f->config.total_steps);
        }
      }
      continue;
    }
    // The pool's speed: steps of ended trials and the running trials'
    // progress (from their progress files) over the time since it started.
    double running_steps = 0.0;
    size_t running_trials = 0, queued = 0;
    for (size_t g = next; g < groups.size(); ++g) queued += groups[g].size();
    for (const auto& [p, r] : running) {
      running_trials += r.trials.size();
      for (size_t k = 0; k < r.trials.size(); ++k) {
        const int64_t step = ReadTrialProgress(TrialDir(opt.exp_dir, r.trials[k]->id));
        running_steps += static_cast<double>(std::max<int64_t>(0, step - r.start_step[k]));
      }
    }
    const double elapsed = Now() - pool_start;
    const double sps = elapsed > 2.0 ? (finished_steps + running_steps) / elapsed : 0.0;
    view.Show(sum.already_done + sum.completed, sum.total, static_cast<int>(running_trials),
              static_cast<int>(queued), sum.failed, sps, remaining_steps - running_steps, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  FailFollowers(*store, followers, sum);
  const double elapsed = Now() - pool_start;
  view.Show(sum.already_done + sum.completed, sum.total, 0, 0, sum.failed,
            elapsed > 0.0 ? finished_steps / elapsed : 0.0, 0.0, true);
  view.End();
  return sum;
}

int RunTrialChild(const std::string& exp_dir, const std::vector<std::string>& ids) {
  std::vector<TrainConfig> configs;
  std::vector<std::string> dirs;
  for (const std::string& id : ids) {
    const std::string dir = TrialDir(exp_dir, id);
    const std::string yaml = ReadTextFile(dir + "/trial.yaml");
    if (yaml.empty()) {
      std::fprintf(stderr, "obspace: error: no trial.yaml in '%s'\n", dir.c_str());
      return 2;
    }
    configs.push_back(FromYaml(yaml));
    dirs.push_back(dir);
  }
  const std::vector<TrialOutcome> outcomes =
      ids.size() == 1 ? std::vector<TrialOutcome>{RunTrial(ids[0], configs[0], dirs[0])}
                      : RunTrialGroup(ids, configs, dirs);
  bool ok = true;
  for (size_t i = 0; i < ids.size(); ++i) {
    WriteFileAtomic(dirs[i] + "/outcome.txt", SerializeOutcome(outcomes[i]));
    if (!outcomes[i].ok) std::fprintf(stderr, "obspace: error: trial %s: %s\n", ids[i].c_str(), outcomes[i].message.c_str());
    ok = ok && outcomes[i].ok;
  }
  return ok ? 0 : 1;
}

}  // namespace obspace
