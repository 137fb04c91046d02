// MPI execution of an experiment: dynamic scheduling from rank 0.
#include <fmt/core.h>
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <functional>
#include <filesystem>
#include <thread>

#include "obspace/study/executor.h"
#include "obspace/study/store.h"
#include "obspace/study/trial_runner.h"

namespace obspace {
namespace {

constexpr int kTagReady = 1;   // worker -> 0: give me work
constexpr int kTagResult = 2;  // worker -> 0: serialized outcome, then ready again
constexpr int kTagWork = 3;    // 0 -> worker: "<id>\n<config yaml>"
constexpr int kTagStop = 4;    // 0 -> worker: no more work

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

RunSummary Scheduler(const Experiment& exp, const RunOptions& opt, int size) {
  std::filesystem::create_directories(opt.exp_dir);
  auto store = ResultStore::Open(StorePath(opt.exp_dir));
  RunSummary sum;
  const std::vector<const Trial*> pending = PrepareRun(exp, *store, sum);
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
          store->CompleteTrial(o.id, o.episodes, o.evals, o.scores, o.wall_seconds);
          ++sum.completed;
        } else {
          store->MarkFailed(o.id, o.message);
          ++sum.failed;
        }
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
  return sum;
}

void Worker(const RunOptions& opt) {
  SendString("", 0, kTagReady);
  for (;;) {
    MPI_Status st;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    const std::string msg = RecvString(0, st.MPI_TAG, nullptr);
    if (st.MPI_TAG == kTagStop) return;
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
    SendString(SerializeOutcome(o), 0, kTagResult);
  }
}

}  // namespace

bool LaunchedUnderMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    const char* s = std::getenv(v);
    if (s && std::atoi(s) > 1) return true;
  }
  const char* slurm = std::getenv("SLURM_NTASKS");
  return slurm && std::atoi(slurm) > 1 && std::getenv("SLURM_PROCID");
}

bool RunOnMpiRoot(const std::function<void()>& work) {
  if (!LaunchedUnderMpi()) {
    work();
    return true;
  }
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::exception_ptr error;
  if (rank == 0) {
    try {
      work();
    } catch (...) {
      error = std::current_exception();
    }
  }
  // A non-blocking barrier polled with sleeps: waiting ranks leave the cores
  // to rank 0's pool (a blocking barrier spins in Open MPI).
  MPI_Request req;
  MPI_Ibarrier(MPI_COMM_WORLD, &req);
  int done = 0;
  while (!done) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (error) std::rethrow_exception(error);
  return rank == 0;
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
    Worker(opt);
    sum.is_root = false;
  }
  MPI_Finalize();
  return sum;
}

}  // namespace obspace
