// MPI execution of an experiment: dynamic scheduling from rank 0.
#include <fmt/core.h>
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <atomic>
#include <deque>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <exception>
#include <functional>
#include <filesystem>
#include <thread>

#include "obspace/study/executor.h"
#include "obspace/study/search_stage.h"
#include "obspace/study/store.h"
#include "obspace/study/trial_runner.h"
#include "obspace/util/files.h"
#include "obspace/util/numbers.h"

namespace obspace {
namespace {

constexpr int kTagReady = 1;   // worker -> 0: give me work
constexpr int kTagResult = 2;  // worker -> 0: serialized outcome, then ready again
constexpr int kTagWork = 3;    // 0 -> worker: "<id>\n<config yaml>"
constexpr int kTagStop = 4;    // 0 -> worker: no more work
constexpr int kTagProbe = 5;   // 0 -> worker: run the probe request in folder <payload> (search stage)
constexpr int kTagProbeDone = 6;  // worker -> 0: "" or why the probe failed, then ready again
constexpr int kTagStageDone = 7;  // 0 -> worker: the stages are over (the grid follows)

std::string RecvString(int source, int tag, MPI_Status* st_out) {
  MPI_Status st;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string s(static_cast<size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (st_out) *st_out = st;
  return s;
}

void SendString(const std::string& s, int dest, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

// A worker's side of a kTagWork message "<id>\n<config yaml>": trains it
// in-process; exceptions become a failed outcome.
TrialOutcome RunWork(const RunOptions& opt, const std::string& msg) {
  const size_t nl = msg.find('\n');
  const std::string id = msg.substr(0, nl);
  TrialOutcome o;
  try {
    o = RunTrial(id, FromYaml(msg.substr(nl + 1)), TrialDir(opt.exp_dir, id));
  } catch (const std::exception& e) {
    o.id = id;
    o.ok = false;
    o.message = e.what();
  }
  return o;
}

RunSummary Scheduler(const Experiment& exp, const RunOptions& opt, int size) {
  std::filesystem::create_directories(opt.exp_dir);
  auto store = ResultStore::Open(StorePath(opt.exp_dir));
  RunSummary sum;
  SameRunFollowers followers;
  const std::vector<const Trial*> pending = PrepareRun(exp, *store, sum, opt.exp_dir, &followers);
  std::deque<const Trial*> queue(pending.begin(), pending.end());
  if (!opt.quiet) {
    std::fprintf(stderr, "[%s] MPI: %d workers, %zu trials to run (%d already done)\n", exp.name.c_str(), size - 1,
                 queue.size(), sum.already_done);
  }
  int active = size - 1;
  int running = 0;
  while (active > 0) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const std::string msg = RecvString(st.MPI_SOURCE, st.MPI_TAG, nullptr);
    if (st.MPI_TAG == kTagResult) {
      --running;
      try {
        const TrialOutcome o = DeserializeOutcome(msg);
        if (o.ok) {
          store->CompleteTrial(o.id, o.episodes, o.evals, o.scores, o.wall_seconds, o.provenance);
          ++sum.completed;
        } else {
          store->MarkFailed(o.id, o.message);
          ++sum.failed;
        }
        // Trials of the same run take its record, or train after all (it failed).
        const auto print = [&](const std::string& line) {
          if (!opt.quiet) std::fprintf(stderr, "[%s] %s\n", exp.name.c_str(), line.c_str());
        };
        for (const Trial* f : SettleFollowers(*store, opt.exp_dir, o.id, followers, sum, print)) queue.push_back(f);
        if (!opt.quiet) {
          std::fprintf(stderr, "[%s] rank %d %s %s | done %d/%d | running %d | queued %zu\n", exp.name.c_str(),
                       st.MPI_SOURCE, o.ok ? "done" : "FAILED", o.id.c_str(), sum.already_done + sum.completed,
                       sum.total, running, queue.size());
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "[%s] rank %d sent a bad outcome: %s\n", exp.name.c_str(), st.MPI_SOURCE, e.what());
        ++sum.failed;
      }
    }
    // Both a fresh READY and a RESULT mean the worker is free.
    if (!queue.empty()) {
      const Trial* t = queue.front();
      queue.pop_front();
      store->MarkRunning(t->id);
      ++running;
      SendString(t->id + "\n" + t->config_yaml, st.MPI_SOURCE, kTagWork);
    } else {
      SendString("", st.MPI_SOURCE, kTagStop);
      --active;
    }
  }
  FailFollowers(*store, followers, sum);
  return sum;
}

// The search and probe stages over MPI. Rank 0 runs the stages in a thread;
// their candidates and probes become requests that the main thread (the only
// one calling MPI) hands to idle workers, which train in-process and answer.
class MpiStageExecutor final : public StageExecutor {
 public:
  struct Request {
    int tag = 0;
    std::string payload;
    std::promise<std::string> reply;
  };
  explicit MpiStageExecutor(int workers) : workers_(workers) {}
  int slots() const override { return workers_; }
  TrialOutcome RunCandidate(const Trial& t) override {
    MakeDirInside(exp_dir, TrialDir(exp_dir, t.id));
    const std::string reply = Submit(kTagWork, t.id + "\n" + t.config_yaml);
    try {
      return DeserializeOutcome(reply);
    } catch (const std::exception& e) {
      TrialOutcome o;
      o.id = t.id;
      o.message = std::string("bad outcome from a worker: ") + e.what();
      return o;
    }
  }
  std::string RunProbe(const std::string& dir) override { return Submit(kTagProbe, dir); }

  // Main thread: the next request, if any.
  std::shared_ptr<Request> Next() {
    std::lock_guard lock(mu_);
    if (queue_.empty()) return nullptr;
    auto r = queue_.front();
    queue_.pop_front();
    return r;
  }
  bool Empty() {
    std::lock_guard lock(mu_);
    return queue_.empty();
  }
  std::string exp_dir;

 private:
  std::string Submit(int tag, std::string payload) {
    auto r = std::make_shared<Request>();
    r->tag = tag;
    r->payload = std::move(payload);
    std::future<std::string> f = r->reply.get_future();
    {
      std::lock_guard lock(mu_);
      queue_.push_back(r);
    }
    return f.get();
  }
  int workers_;
  std::mutex mu_;
  std::deque<std::shared_ptr<Request>> queue_;
};

void StageService(const RunOptions& opt, int size, const std::function<void(StageExecutor*)>& stages) {
  MpiStageExecutor exec(size - 1);
  exec.exp_dir = opt.exp_dir;
  std::atomic<bool> done{false};
  std::exception_ptr error;
  std::thread th([&] {
    try {
      stages(&exec);
    } catch (...) {
      error = std::current_exception();
    }
    done = true;
  });
  std::deque<int> idle;
  std::map<int, std::shared_ptr<MpiStageExecutor::Request>> busy;
  std::set<int> seen;
  for (;;) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      const std::string msg = RecvString(st.MPI_SOURCE, st.MPI_TAG, nullptr);
      if (st.MPI_TAG == kTagReady) {
        seen.insert(st.MPI_SOURCE);
      } else if (busy.count(st.MPI_SOURCE)) {
        busy[st.MPI_SOURCE]->reply.set_value(msg);
        busy.erase(st.MPI_SOURCE);
      }
      idle.push_back(st.MPI_SOURCE);
      continue;
    }
    bool sent = false;
    while (!idle.empty()) {
      auto r = exec.Next();
      if (!r) break;
      const int w = idle.front();
      idle.pop_front();
      SendString(r->payload, w, r->tag);
      busy[w] = r;
      sent = true;
    }
    if (done && busy.empty() && exec.Empty() && static_cast<int>(seen.size()) == size - 1) break;
    if (!sent) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  th.join();
  for (int w = 1; w < size; ++w) SendString("", w, kTagStageDone);
  if (error) std::rethrow_exception(error);
}

// A worker rank: serves rank 0's trials (and, in the stages, probes) until
// `stop_tag` arrives (kTagStop after the grid, kTagStageDone after the stages).
void Serve(const RunOptions& opt, int stop_tag) {
  SendString("", 0, kTagReady);
  for (;;) {
    MPI_Status st;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    const std::string msg = RecvString(0, st.MPI_TAG, nullptr);
    if (st.MPI_TAG == stop_tag) return;
    if (st.MPI_TAG == kTagProbe) {
      const int rc = RunProbeChild(msg);
      SendString(rc == 0 ? "" : fmt::format("probe exited with code {} on a worker (see its stderr)", rc), 0,
                 kTagProbeDone);
      continue;
    }
    SendString(SerializeOutcome(RunWork(opt, msg)), 0, kTagResult);
  }
}

}  // namespace

bool RunStagesMpi(const RunOptions& opt, const std::function<void(StageExecutor*)>& stages) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size < 2) {
    stages(nullptr);
    return true;
  }
  if (rank == 0) {
    StageService(opt, size, stages);
  } else {
    Serve(opt, kTagStageDone);
  }
  return rank == 0;
}

namespace {

// A launcher's variable as a whole number; 0 when unset or not a number.
int64_t EnvInteger(const char* name) {
  const char* s = std::getenv(name);
  return s ? ReadInteger(s).value_or(0) : 0;
}

}  // namespace

bool LaunchedUnderMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (EnvInteger(v) > 1) return true;
  return EnvInteger("SLURM_NTASKS") > 1 && std::getenv("SLURM_PROCID");
}

int MpiRankFromEnvironment() {
  // The rank of the launcher whose size variable LaunchedUnderMpi saw (an
  // outer launcher's stale variables must not decide who writes).
  const std::pair<const char*, const char*> kinds[] = {{"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK"},
                                                        {"PMI_SIZE", "PMI_RANK"},
                                                        {"PMIX_SIZE", "PMIX_RANK"},
                                                        {"SLURM_NTASKS", "SLURM_PROCID"}};
  for (const auto& [size, rank] : kinds) {
    if (EnvInteger(size) > 1 && std::getenv(rank)) return static_cast<int>(EnvInteger(rank));
  }
  return 0;
}

RunSummary RunMpi(const Experiment& exp, const RunOptions& opt) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  RunSummary sum;
  if (size < 2) {
    sum = RunLocal(exp, opt);
  } else if (rank == 0) {
    sum = Scheduler(exp, opt, size);
  } else {
    Serve(opt, kTagStop);
    sum.is_root = false;
  }
  MPI_Finalize();
  return sum;
}

}  // namespace obspace
