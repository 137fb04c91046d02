// Observation selection in one training run (docs/search.md, "One-run
// methods"): instead of training a fresh agent per candidate space, as the
// paper's Algorithm 1 does, one agent is trained on the start space plus every
// candidate group, and the groups are scored on that one run.
//
//   masked:   the run hides each group at random per episode (zero-filled,
//             with one 0/1 input per group saying whether it is visible:
//             TrainConfig::mask), so the one policy can be scored on any
//             subset; Algorithm 1's greedy rounds then run on those scores
//             (deterministic episodes with the groups outside the candidate
//             hidden) instead of on fresh trainings.
//   saliency: the run sees every group; the gradient of the actor's
//             deterministic action and of the critics' value with respect to
//             each input, over states of its replay buffer, times the input's
//             spread there, is averaged per group; a group is kept when the
//             actor's is at least `threshold` times the start space's.
//   gates:    the run sees every group under a group lasso on the input
//             layer (TrainConfig::lasso: after every update each group's
//             columns of the first layers shrink by the proximal step), so a
//             group the losses do not need ends near zero weight; a group is
//             kept when its actor column norm per input is at least
//             `threshold` times the start space's.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/search/search.h"

namespace obspace {

// The search method of a search variant: paper (Algorithm 1, the default),
// masked or saliency. Parse throws std::invalid_argument naming the value.
enum class SelectMethod { kPaper, kMasked, kSaliency, kGates };
SelectMethod ParseSelectMethod(const std::string& text);
const char* SelectMethodName(SelectMethod m);
inline constexpr const char* kSelectMethods = "paper, masked, saliency, gates";

// The start space plus each group's channels not in it (in group order).
SpaceSpec FullSpace(const SpaceSpec& start, const std::vector<ChannelGroupSpec>& groups);

// The selector run's training settings: `base` (K steps, the search's SAC
// settings) on FullSpace, and the groups (their channels outside the start)
// as TrainConfig::mask at `rate` (masked) or TrainConfig::lasso with penalty
// `rate` (gates).
TrainConfig SelectorConfig(const TrainConfig& base, SelectMethod method, const SpaceSpec& start,
                           const std::vector<ChannelGroupSpec>& groups, double rate);

// Algorithm 1's Trainer over a trained masked selector: a candidate's score
// is the mean return of `episodes` deterministic episodes (seeds eval_seed +
// i, the same for every candidate) with every mask group whose channels are
// not all in the candidate hidden. Never trains; Probe is refused (a one-run
// method does not prune with Algorithm 2).
// With `margin` > 0 a candidate is accepted only when its gain over the best
// space's score exceeds `margin` standard errors of the paired differences
// of their episodes (both are scored on the same evaluation seeds); 0 is
// Algorithm 1's strict "greater".
class MaskedScorer final : public Trainer {
 public:
  MaskedScorer(SacLearner& selector, int episodes, uint64_t eval_seed, double margin = 0.0);
  double TrainAndScore(const SpaceSpec& space, uint64_t seed, ScoreMetric metric) override;
  ProbeResult Probe(const SpaceSpec& space, uint64_t seed) override;
  bool Beats(const std::string& candidate, double score, const std::string& best, double best_score) override;
  // Env steps of the evaluations so far.
  int64_t evaluation_steps() const { return eval_steps_; }

 private:
  SacLearner& selector_;
  int episodes_;
  uint64_t eval_seed_;
  double margin_;
  int64_t eval_steps_ = 0;
  std::map<std::string, std::vector<double>> returns_;  // each scored space's episode returns
};

// The saliency of one group of inputs: the mean over its dimensions (every
// history lag) and over the sampled states of |d output / d input| times
// the input's standard deviation in the buffer (so that a unit's choice does
// not matter): for the actor, averaged over the action's dimensions of the
// deterministic squashed action; for the critic, min(Q1, Q2) at the
// buffer's action. relative_*: over the start space's value.
struct GroupScore {
  std::string group;
  int dims = 0;
  double actor = 0.0, critic = 0.0;
  double relative_actor = 0.0, relative_critic = 0.0;
  bool selected = false;
};
struct GroupScores {
  double start_actor = 0.0, start_critic = 0.0;
  // What the relative scores divide by: the start space's (the default), or
  // with a saliency `strongest` reference the largest of the start's and
  // the groups' (so a start that carries little does not inflate them).
  double reference_actor = 0.0, reference_critic = 0.0;
  std::vector<GroupScore> groups;  // in the order given
  int64_t samples = 0;                // buffer states averaged over
};

// Saliency of each group on a trained run (no mask; the critics see the
// actor's space), over `samples` states drawn uniformly from its replay
// buffer with `seed` (all of them when it holds fewer). Gradients are exact
// (backpropagation in double through the ReLU networks of ExportState).
// Throws std::invalid_argument when a group has no channel in the run's
// space or the buffer is empty. Relative to the start space's saliency, or
// with `to_strongest` to the largest of the start's and the groups'.
GroupScores MeasureSaliency(SacLearner& run, const SpaceSpec& start, const std::vector<ChannelGroupSpec>& groups,
                               int64_t samples, uint64_t seed, double threshold, bool to_strongest = false);

// The gates method's read-off of a run trained with lasso groups: per group
// the norm of its columns of the actor's first layer (critic: both critics'
// first layers) divided by the square root of its inputs, relative to the
// same over the start space's columns; selected when the actor's relative
// norm is at least `threshold`. samples = 0.
GroupScores MeasureGates(SacLearner& run, const SpaceSpec& start, const std::vector<ChannelGroupSpec>& groups,
                         double threshold);

// The search record of a saliency (or gates) selection: step 0 the start space (score
// 1: the reference), then one step per group in the order given with its
// relative actor saliency as the score, accepted when at least `threshold`;
// the best space grows by each accepted group.
SearchResult ThresholdSelection(const GroupScores& s, const SpaceSpec& start,
                               const std::vector<ChannelGroupSpec>& groups);

// The d action / d input and d min(Q1, Q2) / d input of one state, by
// backpropagation (what MeasureSaliency averages; exposed for the tests):
// actor_grad is act_dim x obs_dim (row a: d tanh(mu_a) / d x), critic_grad
// obs_dim (at `action`, squashed, in [-1, 1]).
struct InputGradients {
  std::vector<double> actor_grad, critic_grad;
};
InputGradients GradientsAt(const SacState& state, const std::vector<int>& hidden, int obs_dim, int act_dim,
                           const float* obs, const float* action);

}  // namespace obspace
