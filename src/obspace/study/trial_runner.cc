#include "obspace/study/trial_runner.h"

#include <fmt/core.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <memory>
#include <stdexcept>

#include "obspace/util/provenance.h"
#include "obspace/rl/lockstep.h"
#include "obspace/rl/run.h"

namespace obspace {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Writes the step counter for the parent's overview, at most once a second.
class ProgressWriter : public TrainCallback {
 public:
  ProgressWriter(std::string path, int64_t total) : path_(std::move(path)), total_(total) {}
  bool OnStep(int64_t step) override {
    if ((step & 255) != 0) return true;
    const double now = Now();
    if (now - last_ < 1.0) return true;
    last_ = now;
    Write(step);
    return true;
  }
  void Write(int64_t step) const {
    const std::string tmp = path_ + ".tmp";
    std::ofstream(tmp) << step << " " << total_ << "\n";
    std::error_code ec;
    std::filesystem::rename(tmp, path_, ec);
  }

 private:
  std::string path_;
  int64_t total_;
  double last_ = 0.0;
};

}  // namespace

std::string SerializeOutcome(const TrialOutcome& o) {
  std::string s = fmt::format("obspace-outcome 1\nid {}\nok {}\nwall {:.17g}\n", o.id, o.ok ? 1 : 0, o.wall_seconds);
  std::string msg = o.message;
  for (char& c : msg)
    if (c == '\n') c = ' ';
  s += "message " + msg + "\n";
  s += fmt::format("scores {:.17g} {:.17g} {:.17g} {}\n", o.scores.all, o.scores.half, o.scores.test, o.scores.episodes);
  s += fmt::format("episodes {}\n", o.episodes.size());
  for (const EpisodeRecord& e : o.episodes)
    s += fmt::format("{} {:.17g} {} {}\n", e.step, e.ret, e.length, e.terminated ? 1 : 0);
  s += fmt::format("evals {}\n", o.evals.size());
  for (const EvalResult& e : o.evals) {
    s += fmt::format("{} {}", e.step, e.returns.size());
    for (size_t k = 0; k < e.returns.size(); ++k) s += fmt::format(" {:.17g} {}", e.returns[k], e.lengths[k]);
    s += "\n";
  }
  if (!o.provenance.empty()) s += "provenance " + o.provenance + "\n";
  return s + "end\n";
}

TrialOutcome DeserializeOutcome(const std::string& text) {
  std::istringstream in(text);
  auto fail = [](const std::string& why) -> TrialOutcome { throw std::runtime_error("bad trial outcome: " + why); };
  std::string tag;
  int version = 0;
  if (!(in >> tag >> version) || tag != "obspace-outcome" || version != 1) return fail("header");
  TrialOutcome o;
  int ok = 0;
  in >> tag >> o.id >> tag >> ok >> tag >> o.wall_seconds >> tag;
  o.ok = ok != 0;
  std::getline(in, o.message);
  if (!o.message.empty() && o.message[0] == ' ') o.message.erase(0, 1);
  in >> tag >> o.scores.all >> o.scores.half >> o.scores.test >> o.scores.episodes;
  size_t n = 0;
  in >> tag >> n;
  if (tag != "episodes") return fail("episodes");
  o.episodes.resize(n);
  for (EpisodeRecord& e : o.episodes) {
    int term = 0;
    in >> e.step >> e.ret >> e.length >> term;
    e.terminated = term != 0;
  }
  in >> tag >> n;
  if (tag != "evals") return fail("evals");
  o.evals.resize(n);
  for (EvalResult& e : o.evals) {
    size_t k = 0;
    in >> e.step >> k;
    e.returns.resize(k);
    e.lengths.resize(k);
    double sum = 0, len = 0;
    for (size_t i = 0; i < k; ++i) {
      in >> e.returns[i] >> e.lengths[i];
      sum += e.returns[i];
      len += static_cast<double>(e.lengths[i]);
    }
    e.mean = k ? sum / k : 0.0;
    double sq = 0;
    for (double r : e.returns) sq += (r - e.mean) * (r - e.mean);
    e.std = k ? std::sqrt(sq / k) : 0.0;
    e.mean_length = k ? len / k : 0.0;
  }
  in >> tag;
  if (tag == "provenance") {  // absent in outcomes of older programs
    std::getline(in, o.provenance);
    if (!o.provenance.empty() && o.provenance[0] == ' ') o.provenance.erase(0, 1);
    in >> tag;
  }
  if (tag != "end" || !in) return fail("truncated");
  return o;
}

namespace {

void Finish(SacLearner& learner, TrialOutcome& o) {
  o.scores = FinishRun(learner);
  o.episodes = learner.episodes();
  o.evals = learner.evaluations();
  o.provenance = learner.ProvenanceRecordLine();
  o.ok = true;
}

}  // namespace

TrialOutcome RunTrial(const std::string& id, const TrainConfig& config, const std::string& run_dir) {
  TrialOutcome o;
  o.id = id;
  const double t0 = Now();
  double earlier = 0.0;  // what earlier processes of a resumed run trained
  try {
    auto learner = OpenRun("trial " + id, config, run_dir);
    earlier = learner->earlier_seconds();
    ProgressWriter progress(run_dir + "/progress", config.total_steps);
    learner->Learn(&progress);
    progress.Write(learner->steps_done());
    Finish(*learner, o);
  } catch (const std::exception& e) {
    o.ok = false;
    o.message = e.what();
  }
  o.wall_seconds = Now() - t0 + earlier;
  return o;
}

std::vector<TrialOutcome> RunTrialGroup(const std::vector<std::string>& ids, const std::vector<TrainConfig>& configs,
                                        const std::vector<std::string>& run_dirs) {
  if (ids.size() != configs.size() || ids.size() != run_dirs.size())
    throw std::invalid_argument("RunTrialGroup: ids, configs and run folders differ in number");
  const double t0 = Now();
  const size_t n = ids.size();
  std::vector<TrialOutcome> out(n);
  std::vector<std::unique_ptr<SacLearner>> learners(n);
  std::vector<std::unique_ptr<ProgressWriter>> progress(n);
  std::vector<LockstepMember> members;
  std::vector<size_t> member_of;
  for (size_t i = 0; i < n; ++i) {
    out[i].id = ids[i];
    try {
      learners[i] = OpenRun("trial " + ids[i], configs[i], run_dirs[i]);
      progress[i] = std::make_unique<ProgressWriter>(run_dirs[i] + "/progress", configs[i].total_steps);
      members.push_back({learners[i].get(), progress[i].get()});
      member_of.push_back(i);
    } catch (const std::exception& e) {
      out[i].message = e.what();
    }
  }
  try {
    LearnLockstep(members);
  } catch (const std::exception& e) {
    // Members are not told apart here: none of them gets a result.
    for (size_t i : member_of) out[i].message = std::string("lockstep group: ") + e.what();
    member_of.clear();
  }
  for (size_t i : member_of) {
    try {
      progress[i]->Write(learners[i]->steps_done());
      Finish(*learners[i], out[i]);
    } catch (const std::exception& e) {
      out[i].message = e.what();
    }
  }
  // Every member ran from the group's start to its end (plus what earlier
  // processes of a resumed member trained).
  const double wall = Now() - t0;
  for (size_t i = 0; i < n; ++i) out[i].wall_seconds = wall + (learners[i] ? learners[i]->earlier_seconds() : 0.0);
  return out;
}

int64_t ReadTrialProgress(const std::string& run_dir) {
  std::ifstream f(run_dir + "/progress");
  int64_t step = 0;
  if (f >> step) return step;
  return 0;
}

}  // namespace obspace
