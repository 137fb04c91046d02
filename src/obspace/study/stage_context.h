// Internal to study/: what the search stage and the probe stage share: the
// pool's slots, the stage context (store, executor, console), the local
// executor, and Algorithm 2 requests run as child processes.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <utility>

#include "obspace/search/probe.h"
#include "obspace/study/search_stage.h"
#include "obspace/study/store.h"

namespace obspace {

// A counting semaphore that hands free slots to the waiter with the lowest
// priority value first (ties: first come, first served), so the candidate a
// search is waiting for goes before speculative ones.
class Slots {
 public:
  explicit Slots(int n) : free_(n) {}
  void Acquire(int64_t priority) { Acquire(priority, [] { return false; }); }
  // Waits for a slot (lowest priority first, then first come), or until
  // `cancelled()` is true, checked whenever the slots change and after
  // Poke(); false when cancelled (no slot taken). `cancelled` must not
  // take a lock that is held while calling into these slots.
  bool Acquire(int64_t priority, const std::function<bool()>& cancelled) {
    std::unique_lock lock(mu_);
    const std::pair<int64_t, uint64_t> me{priority, seq_++};
    waiting_.insert(me);
    bool stop = false;
    cv_.wait(lock, [&] {
      stop = cancelled();
      return stop || (free_ > 0 && *waiting_.begin() == me);
    });
    waiting_.erase(me);
    if (!stop) --free_;
    cv_.notify_all();
    return !stop;
  }
  // Wakes the waiters to look at their `cancelled` again.
  void Poke() {
    std::lock_guard lock(mu_);
    cv_.notify_all();
  }
  void Release() {
    std::lock_guard lock(mu_);
    ++free_;
    cv_.notify_all();
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  int free_;
  uint64_t seq_ = 0;
  std::set<std::pair<int64_t, uint64_t>> waiting_;
};

class SlotGuard {
 public:
  SlotGuard(Slots& s, int64_t priority) : s_(s) { s_.Acquire(priority); }
  // A slot unless `cancelled()` comes true first (then held() is false).
  SlotGuard(Slots& s, int64_t priority, const std::function<bool()>& cancelled)
      : s_(s), held_(s_.Acquire(priority, cancelled)) {}
  bool held() const { return held_; }
  ~SlotGuard() { Release(); }
  // Gives the slot back before the end of the scope (once).
  void Release() {
    if (held_) s_.Release();
    held_ = false;
  }
  SlotGuard(const SlotGuard&) = delete;
  SlotGuard& operator=(const SlotGuard&) = delete;

 private:
  Slots& s_;
  bool held_ = true;
};

// What this process's searches and probes are producing now (a candidate's
// run: its RunKey's hash; probe folders), so that two searches that need the
// same run (the paper's and the fast mode's start space or twin candidates,
// an Algorithm 2 policy of the same accepted space) train it once: the
// second waits for the first and reads or takes its result (same_runs.h). Only a producer that holds a pool slot claims (TryAcquire), so
// a claim never waits behind a speculative prefetch's priority; one that
// finds the run claimed gives its slot back and waits (WaitFree).
class Claims {
 public:
  bool TryAcquire(const std::string& key) {
    std::lock_guard lock(mu_);
    return held_.insert(key).second;
  }
  void WaitFree(const std::string& key) {
    std::unique_lock lock(mu_);
    cv_.wait(lock, [&] { return !held_.count(key); });
  }
  void Release(const std::string& key) {
    std::lock_guard lock(mu_);
    held_.erase(key);
    cv_.notify_all();
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  std::set<std::string> held_;
};

// Releases a claim taken with TryAcquire when it goes out of scope (also
// when the run throws; the store or the missing result then says so).
class ClaimGuard {
 public:
  ClaimGuard(Claims& c, std::string key) : c_(c), key_(std::move(key)) {}
  ~ClaimGuard() { c_.Release(key_); }
  ClaimGuard(const ClaimGuard&) = delete;
  ClaimGuard& operator=(const ClaimGuard&) = delete;

 private:
  Claims& c_;
  std::string key_;
};

struct StageContext {
  const Experiment* exp = nullptr;
  RunOptions opt;
  std::string candidates;  // experiment name of the candidate trials
  std::unique_ptr<ResultStore> store;
  std::mutex store_mu;
  std::unique_ptr<Slots> slots;
  Claims claims;  // runs being produced now (one producer per run: RunKey of a candidate, probe folder)
  StageExecutor* exec = nullptr;
  std::unique_ptr<StageExecutor> owned_exec;
  std::mutex print_mu;
  std::atomic<int> trained{0}, reused{0}, probes{0};

  void Print(const std::string& line) {
    if (opt.quiet) return;
    std::lock_guard lock(print_mu);
    std::fprintf(stderr, "%s\n", line.c_str());
  }
};

// Waits for a child and says why it failed ("" when it exited with 0).
std::string WaitChild(pid_t pid, const std::string& log);

// Sets the context's executor (the given one or a local pool) and its slots.
void UseExecutor(StageContext& ctx, StageExecutor* exec);

// The probe request of cfg (normalized for the probe's training: no
// evaluations, no checkpoints); its hash names the request's folder.
std::string ProbeRequest(TrainConfig& cfg, double dropout, const ProbeOptions& popt);

// Algorithm 2 on cfg.space as a child process of the pool (or its stored
// result): trains cfg.total_steps with input dropout, then tests. Its
// probe.yaml is the request plus cfg.checkpoint_freq, how often the child
// checkpoints the dropout policy's training in <folder>/run (so a stopped
// probe resumes where it was; 0: no checkpoints).
ProbeResult RunProbeRequest(StageContext& ctx, TrainConfig cfg, double dropout, const ProbeOptions& popt,
                            const std::string& tag);

}  // namespace obspace
