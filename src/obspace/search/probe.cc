#include "obspace/search/probe.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace obspace {
namespace {

struct Scored {
  double mean = 0.0, std = 0.0;
  std::vector<double> returns;
};

Scored Score(const Policy& policy, Env& env, int episodes, uint64_t seed, const ObsOverride& ov) {
  const EvalResult r = EvaluatePolicy(policy, env, episodes, seed, ov);
  return Scored{r.mean, r.std, r.returns};
}

// Standard error of the mean paired difference base - permuted.
double PairedStderr(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n < 2) return 0.0;
  double mean = 0.0;
  for (size_t i = 0; i < n; ++i) mean += (a[i] - b[i]) / n;
  double sq = 0.0;
  for (size_t i = 0; i < n; ++i) sq += (a[i] - b[i] - mean) * (a[i] - b[i] - mean);
  return std::sqrt(sq / (n - 1) / n);
}

// Replaces the given observation offsets by U(lo, hi) of their observed range.
ObsOverride Randomize(std::vector<int> dims, const ObservedRange& range) {
  return [dims = std::move(dims), &range](std::span<float> obs, Rng& rng) {
    for (int d : dims) obs[d] = static_cast<float>(rng.Uniform(range.lo[d], range.hi[d]));
  };
}

}  // namespace

ObservedRange RangeOf(const ReplayBuffer& buffer) {
  ObservedRange r;
  const int d = buffer.obs_dim();
  r.lo.assign(d, std::numeric_limits<float>::infinity());
  r.hi.assign(d, -std::numeric_limits<float>::infinity());
  for (int64_t i = 0; i < buffer.size(); ++i) {
    for (int k = 0; k < d; ++k) {
      const float v = buffer.obs()[i * d + k];
      r.lo[k] = std::min(r.lo[k], v);
      r.hi[k] = std::max(r.hi[k], v);
    }
  }
  for (int k = 0; k < d; ++k)
    if (r.lo[k] > r.hi[k]) r.lo[k] = r.hi[k] = 0.0f;  // empty buffer
  return r;
}

ProbeResult DropoutPermutationTest(const Policy& policy, Env& env, const ObservationSpace& space,
                                   const ObservedRange& range, const ProbeOptions& opt) {
  ProbeResult out;
  const Scored base = Score(policy, env, opt.episodes, opt.eval_seed, nullptr);
  out.base_score = base.mean;
  out.base_std = base.std;
  const double denom = std::max(std::abs(base.mean), 1e-9);
  for (const ChannelRequest& req : space.spec().channels) {
    ChannelImportance ci;
    ci.channel = req.name;
    const std::vector<int> dims = space.Dims(req.name);
    const Scored perm = Score(policy, env, opt.episodes, opt.eval_seed, Randomize(dims, range));
    ci.score = perm.mean;
    // The paper's prose: importance is positive when randomizing hurts.
    ci.importance = (base.mean - perm.mean) / denom;
    ci.diff_stderr = PairedStderr(base.returns, perm.returns) / denom;
    if (opt.per_dimension) {
      const ChannelSlice* s0 = space.Find(req.name).front();
      for (int k = 0; k < s0->size; ++k) {
        std::vector<int> one;
        for (const ChannelSlice* s : space.Find(req.name)) one.push_back(s->offset + k);
        const Scored p = Score(policy, env, opt.episodes, opt.eval_seed, Randomize(one, range));
        ci.dim_importance.push_back((base.mean - p.mean) / denom);
        ci.dim_labels.push_back(s0->labels[k]);
      }
    }
    if (ci.importance < opt.threshold) out.removed.push_back(ci.channel);
    out.channels.push_back(std::move(ci));
  }
  return out;
}

}  // namespace obspace
