#include "obspace/rl/evaluation.h"

#include <limits>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace obspace {

void MeanStd(const std::vector<double>& x, double& mean, double& std) {
  mean = x.empty() ? 0.0 : std::accumulate(x.begin(), x.end(), 0.0) / x.size();
  double sq = 0.0;
  for (double v : x) sq += (v - mean) * (v - mean);
  std = x.empty() ? 0.0 : std::sqrt(sq / x.size());
}

void Summarize(EvalResult& r) {
  MeanStd(r.returns, r.mean, r.std);
  const size_t n = r.lengths.size();
  r.mean_length = n ? std::accumulate(r.lengths.begin(), r.lengths.end(), 0.0) / n : 0.0;
}

EvalResult EvaluatePolicy(const Policy& policy, Env& env, int episodes, uint64_t seed,
                          const ObsOverride& override_obs, const StepObserver& observe) {
  EvalResult r;
  std::vector<float> obs(env.obs_dim()), action(env.action_dim());
  for (int ep = 0; ep < episodes; ++ep) {
    auto o = env.Reset(seed + ep);
    Rng override_rng(seed + ep + 0x0BADC0DEULL);
    double ret = 0.0;
    int64_t len = 0;
    if (observe) observe(env, ep, 0, 0.0);
    for (;;) {
      std::copy(o.begin(), o.end(), obs.begin());
      if (override_obs) override_obs(obs, override_rng);
      policy(obs, action);
      const StepResult s = env.Step(action);
      ret += s.reward;
      ++len;
      if (observe) observe(env, ep, len, ret);
      if (s.terminated || s.truncated) break;
      o = s.observation;
    }
    r.returns.push_back(ret);
    r.lengths.push_back(len);
  }
  Summarize(r);
  return r;
}

double RunningMeanReturn(const std::vector<EpisodeRecord>& episodes, int64_t step) {
  double sum = 0.0;
  int64_t n = 0;
  for (const EpisodeRecord& e : episodes) {
    if (e.step > step) break;  // in the order they ended
    sum += e.ret;
    ++n;
  }
  return n > 0 ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace obspace
