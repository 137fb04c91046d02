#include "obspace/search/one_run.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "obspace/util/rng.h"

namespace obspace {

namespace {

// A group's channels that the start space does not have already.
std::vector<std::string> OutsideStart(const ChannelGroupSpec& g, const SpaceSpec& start) {
  std::vector<std::string> outside;
  for (const std::string& c : g.channels)
    if (!start.Has(c)) outside.push_back(c);
  return outside;
}

}  // namespace

SelectMethod ParseSelectMethod(const std::string& text) {
  if (text == "paper") return SelectMethod::kPaper;
  if (text == "masked") return SelectMethod::kMasked;
  if (text == "saliency") return SelectMethod::kSaliency;
  if (text == "gates") return SelectMethod::kGates;
  throw std::invalid_argument(fmt::format("method '{}' is not a search method; valid: {}", text, kSelectMethods));
}

const char* SelectMethodName(SelectMethod m) {
  switch (m) {
    case SelectMethod::kPaper: return "paper";
    case SelectMethod::kMasked: return "masked";
    case SelectMethod::kSaliency: return "saliency";
    case SelectMethod::kGates: return "gates";
  }
  return "paper";
}

SpaceSpec FullSpace(const SpaceSpec& start, const std::vector<ChannelGroupSpec>& groups) {
  SpaceSpec full = start;
  for (const ChannelGroupSpec& g : groups)
    for (const std::string& c : g.channels)
      if (!full.Has(c)) full.channels.push_back(ChannelRequest{c, {}, false});
  if (full.channels.size() != start.channels.size()) full.name = "custom";
  return full;
}

TrainConfig SelectorConfig(const TrainConfig& base, SelectMethod method, const SpaceSpec& start,
                           const std::vector<ChannelGroupSpec>& groups, double rate) {
  if (method == SelectMethod::kPaper) throw std::logic_error("SelectorConfig: the paper's search has no selector run");
  TrainConfig cfg = base;
  cfg.space = FullSpace(start, groups);
  cfg.sac.dropout = 0.0;
  cfg.stop_below.clear();
  cfg.mask = GroupMask{};
  cfg.lasso = GroupLasso{};
  InputGroups outside_start;
  for (const ChannelGroupSpec& g : groups) {
    const std::vector<std::string> outside = OutsideStart(g, start);
    // The config's text keeps names to [A-Za-z0-9_.-] (a custom group may be
    // called anything): the records keep the group's own name.
    std::string name = g.name;
    for (char& ch : name)
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '.' && ch != '-') ch = '_';
    for (const auto& [other, unused] : outside_start)
      if (other == name) name += "_" + std::to_string(outside_start.size());
    if (!outside.empty()) outside_start.emplace_back(name, outside);
  }
  if (method == SelectMethod::kMasked) cfg.mask = GroupMask{outside_start, rate};
  if (method == SelectMethod::kGates) cfg.lasso = GroupLasso{outside_start, rate};
  return cfg;
}

// --- masked ---

MaskedScorer::MaskedScorer(SacLearner& selector, int episodes, uint64_t eval_seed, double margin)
    : selector_(selector), episodes_(episodes), eval_seed_(eval_seed), margin_(margin) {
  if (!selector.config().mask.Active()) throw std::invalid_argument("MaskedScorer needs a run trained with mask groups");
}

double MaskedScorer::TrainAndScore(const SpaceSpec& space, uint64_t /*seed*/, ScoreMetric /*metric*/) {
  const auto& groups = selector_.config().mask.groups;
  std::vector<uint8_t> visible(groups.size(), 0);
  for (size_t g = 0; g < groups.size(); ++g) {
    visible[g] = std::all_of(groups[g].second.begin(), groups[g].second.end(),
                             [&](const std::string& c) { return space.Has(c); });
  }
  const EvalResult r = selector_.EvaluateMasked(visible, episodes_, eval_seed_);
  for (int64_t n : r.lengths) eval_steps_ += n;
  returns_[space.ToString()] = r.returns;
  return r.mean;
}

bool MaskedScorer::Beats(const std::string& candidate, double score, const std::string& best, double best_score) {
  if (margin_ <= 0.0) return score > best_score;
  const auto c = returns_.find(candidate), b = returns_.find(best);
  if (c == returns_.end() || b == returns_.end() || c->second.size() != b->second.size() || c->second.size() < 2) {
    throw std::logic_error("masked margin: the episodes of '" + candidate + "' or '" + best + "' were not scored here");
  }
  const size_t n = c->second.size();
  double mean = 0.0;
  for (size_t i = 0; i < n; ++i) mean += (c->second[i] - b->second[i]) / static_cast<double>(n);
  double var = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double d = c->second[i] - b->second[i] - mean;
    var += d * d / static_cast<double>(n - 1);
  }
  return mean > margin_ * std::sqrt(var / static_cast<double>(n));
}

ProbeResult MaskedScorer::Probe(const SpaceSpec& /*space*/, uint64_t /*seed*/) {
  throw std::logic_error("the masked method does not prune with Algorithm 2");
}

// --- saliency ---

namespace {

// A ReLU MLP's forward and backward in double, weights row-major [out x in]
// in LibTorch's order starting at `p`.
struct Mlp {
  const float* p = nullptr;
  int in = 0;
  std::vector<int> hidden;
  // Offsets of each hidden layer's weight and bias, then the next block.
  std::vector<size_t> w, b;
  size_t end = 0;

  Mlp(const float* params, int in_dim, const std::vector<int>& h) : p(params), in(in_dim), hidden(h) {
    size_t off = 0;
    int prev = in;
    for (int n : hidden) {
      w.push_back(off);
      off += static_cast<size_t>(n) * prev;
      b.push_back(off);
      off += n;
      prev = n;
    }
    end = off;
  }

  // Activations of every hidden layer (post-ReLU) for input x.
  void Forward(const double* x, std::vector<std::vector<double>>& act) const {
    act.resize(hidden.size());
    const double* prev = x;
    int prev_n = in;
    for (size_t l = 0; l < hidden.size(); ++l) {
      act[l].assign(hidden[l], 0.0);
      for (int o = 0; o < hidden[l]; ++o) {
        double s = p[b[l] + o];
        const float* row = p + w[l] + static_cast<size_t>(o) * prev_n;
        for (int i = 0; i < prev_n; ++i) s += row[i] * prev[i];
        act[l][o] = s > 0.0 ? s : 0.0;
      }
      prev = act[l].data();
      prev_n = hidden[l];
    }
  }

  // d out / d x for out = v . h_last (v over the last hidden layer), given
  // the activations of Forward; the gradient over the first `n` inputs.
  std::vector<double> Backward(std::vector<double> v, const std::vector<std::vector<double>>& act, int n) const {
    for (size_t l = hidden.size(); l-- > 0;) {
      const int prev_n = l == 0 ? in : hidden[l - 1];
      std::vector<double> g(prev_n, 0.0);
      for (int o = 0; o < hidden[l]; ++o) {
        if (act[l][o] <= 0.0 || v[o] == 0.0) continue;
        const float* row = p + w[l] + static_cast<size_t>(o) * prev_n;
        for (int i = 0; i < prev_n; ++i) g[i] += v[o] * row[i];
      }
      v = std::move(g);
    }
    v.resize(n);
    return v;
  }
};

// Which input dimensions each group (its channels outside the start) and
// the start space own in `space`; throws naming `what` for a group without any.
std::vector<std::vector<int>> InputDims(const ObservationSpace& space, const SpaceSpec& start,
                                        const std::vector<ChannelGroupSpec>& groups, const char* what,
                                        std::vector<int>& start_dims) {
  const auto dims_of = [&](const std::vector<std::string>& channels) {
    std::vector<int> dims;
    for (const std::string& c : channels) {
      const std::vector<int> own = space.Dims(c);
      dims.insert(dims.end(), own.begin(), own.end());
    }
    return dims;
  };
  std::vector<std::string> start_channels;
  for (const ChannelRequest& r : start.channels) start_channels.push_back(r.name);
  start_dims = dims_of(start_channels);
  std::vector<std::vector<int>> out;
  for (const ChannelGroupSpec& g : groups) {
    out.push_back(dims_of(OutsideStart(g, start)));
    if (out.back().empty()) {
      throw std::invalid_argument(fmt::format("{}: group '{}' has no input outside the start space in {}", what, g.name,
                                              space.spec().ToString()));
    }
  }
  return out;
}

// Scores relative to the start's, selected at `threshold` of the actor's.
void Relate(GroupScores& out, double threshold, bool to_strongest = false) {
  out.reference_actor = out.start_actor;
  out.reference_critic = out.start_critic;
  if (to_strongest) {
    for (const GroupScore& gs : out.groups) {
      out.reference_actor = std::max(out.reference_actor, gs.actor);
      out.reference_critic = std::max(out.reference_critic, gs.critic);
    }
  }
  for (GroupScore& gs : out.groups) {
    gs.relative_actor = out.reference_actor > 0.0 ? gs.actor / out.reference_actor : 0.0;
    gs.relative_critic = out.reference_critic > 0.0 ? gs.critic / out.reference_critic : 0.0;
    gs.selected = gs.relative_actor >= threshold;
  }
}

}  // namespace

InputGradients GradientsAt(const SacState& state, const std::vector<int>& hidden, int obs_dim, int act_dim,
                           const float* obs, const float* action) {
  InputGradients out;
  const int H = hidden.back();
  std::vector<double> x(obs, obs + obs_dim);
  // Actor: trunk, then mu [A x H] (log_std is not part of the deterministic action).
  const Mlp trunk(state.actor.data(), obs_dim, hidden);
  std::vector<std::vector<double>> act;
  trunk.Forward(x.data(), act);
  const float* mu_w = state.actor.data() + trunk.end;
  const float* mu_b = mu_w + static_cast<size_t>(act_dim) * H;
  out.actor_grad.assign(static_cast<size_t>(act_dim) * obs_dim, 0.0);
  for (int a = 0; a < act_dim; ++a) {
    double mu = mu_b[a];
    for (int k = 0; k < H; ++k) mu += mu_w[static_cast<size_t>(a) * H + k] * act.back()[k];
    const double t = std::tanh(mu);
    std::vector<double> v(H);
    for (int k = 0; k < H; ++k) v[k] = (1.0 - t * t) * mu_w[static_cast<size_t>(a) * H + k];
    const std::vector<double> g = trunk.Backward(std::move(v), act, obs_dim);
    std::copy(g.begin(), g.end(), out.actor_grad.begin() + static_cast<size_t>(a) * obs_dim);
  }
  // Critics: q = out . h_last + bias on [obs, action]; the smaller one's gradient.
  std::vector<double> xa = x;
  xa.insert(xa.end(), action, action + act_dim);
  const Mlp q1(state.critic.data(), obs_dim + act_dim, hidden);
  const size_t q_size = q1.end + H + 1;
  const Mlp q2(state.critic.data() + q_size, obs_dim + act_dim, hidden);
  double best_q = 0.0;
  for (int twin = 0; twin < 2; ++twin) {
    const Mlp& q = twin == 0 ? q1 : q2;
    std::vector<std::vector<double>> h;
    q.Forward(xa.data(), h);
    const float* ow = q.p + q.end;
    double v = ow[H];
    for (int k = 0; k < H; ++k) v += ow[k] * h.back()[k];
    if (twin == 1 && v >= best_q) break;
    best_q = v;
    out.critic_grad = q.Backward(std::vector<double>(ow, ow + H), h, obs_dim);
  }
  return out;
}

GroupScores MeasureSaliency(SacLearner& run, const SpaceSpec& start, const std::vector<ChannelGroupSpec>& groups,
                               int64_t samples, uint64_t seed, double threshold, bool to_strongest) {
  const ObservationSpace& space = *run.space();
  const ReplayBuffer& buf = run.buffer();
  if (run.config().mask.Active() || run.critic_space()) {
    throw std::invalid_argument("saliency needs a run without mask groups whose critics see the actor's space");
  }
  if (buf.size() == 0) throw std::invalid_argument("saliency: the run's replay buffer is empty");
  const int D = space.dim(), A = buf.act_dim();
  std::vector<int> start_dims;
  const std::vector<std::vector<int>> group_dims = InputDims(space, start, groups, "saliency", start_dims);
  // The states: uniform draws (or every row of a small buffer).
  const int64_t n = buf.size();
  std::vector<int64_t> rows;
  if (samples >= n) {
    for (int64_t i = 0; i < n; ++i) rows.push_back(i);
  } else {
    Rng rng(seed);
    for (int64_t i = 0; i < samples; ++i) rows.push_back(static_cast<int64_t>(rng.Uniform01() * static_cast<double>(n)));
  }
  // Each input's spread over those states.
  std::vector<double> mean(D, 0.0), sd(D, 0.0);
  for (int64_t r : rows)
    for (int d = 0; d < D; ++d) mean[d] += buf.obs()[r * D + d] / static_cast<double>(rows.size());
  for (int64_t r : rows)
    for (int d = 0; d < D; ++d) {
      const double e = buf.obs()[r * D + d] - mean[d];
      sd[d] += e * e / static_cast<double>(rows.size());
    }
  for (double& s : sd) s = std::sqrt(s);
  const SacState state = run.backend().ExportState();
  const std::vector<int>& hidden = run.config().sac.hidden;
  std::vector<double> actor_sal(D, 0.0), critic_sal(D, 0.0);
  for (int64_t r : rows) {
    const InputGradients g = GradientsAt(state, hidden, D, A, buf.obs().data() + r * D, buf.actions().data() + r * A);
    for (int d = 0; d < D; ++d) {
      double a = 0.0;
      for (int k = 0; k < A; ++k) a += std::abs(g.actor_grad[static_cast<size_t>(k) * D + d]);
      actor_sal[d] += a / A * sd[d];
      critic_sal[d] += std::abs(g.critic_grad[d]) * sd[d];
    }
  }
  const auto average = [&](const std::vector<double>& per_dim, const std::vector<int>& dims) {
    double s = 0.0;
    for (int d : dims) s += per_dim[d];
    return dims.empty() ? 0.0 : s / (static_cast<double>(dims.size()) * static_cast<double>(rows.size()));
  };
  GroupScores out;
  out.samples = static_cast<int64_t>(rows.size());
  out.start_actor = average(actor_sal, start_dims);
  out.start_critic = average(critic_sal, start_dims);
  for (size_t i = 0; i < groups.size(); ++i) {
    GroupScore gs;
    gs.group = groups[i].name;
    gs.dims = static_cast<int>(group_dims[i].size());
    gs.actor = average(actor_sal, group_dims[i]);
    gs.critic = average(critic_sal, group_dims[i]);
    out.groups.push_back(gs);
  }
  Relate(out, threshold, to_strongest);
  return out;
}

GroupScores MeasureGates(SacLearner& run, const SpaceSpec& start, const std::vector<ChannelGroupSpec>& groups,
                         double threshold) {
  const ObservationSpace& space = *run.space();
  if (!run.config().lasso.Active() || run.critic_space()) {
    throw std::invalid_argument("gates needs a run trained with lasso groups whose critics see the actor's space");
  }
  std::vector<int> start_dims;
  const std::vector<std::vector<int>> group_dims = InputDims(space, start, groups, "gates", start_dims);
  const SacState state = run.backend().ExportState();
  const std::vector<int>& hidden = run.config().sac.hidden;
  const int D = space.dim(), A = run.task()->action_dim(), H0 = hidden.front();
  // actor: trunk.fc0.weight [H0 x D] first; critics: q1.fc0.weight [H0 x (D + A)]
  // first, q2's after q1's layers and output.
  size_t q_size = 0;
  int prev = D + A;
  for (int h : hidden) {
    q_size += static_cast<size_t>(h) * prev + h;
    prev = h;
  }
  q_size += static_cast<size_t>(prev) + 1;
  const auto norm_per_input = [&](const float* W, int rows, int ld, const std::vector<int>& dims) {
    double sq = 0.0;
    for (int r = 0; r < rows; ++r)
      for (int d : dims) sq += static_cast<double>(W[static_cast<size_t>(r) * ld + d]) * W[static_cast<size_t>(r) * ld + d];
    return dims.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(dims.size()));
  };
  const auto critic_norm = [&](const std::vector<int>& dims) {
    const double a = norm_per_input(state.critic.data(), H0, D + A, dims);
    const double b = norm_per_input(state.critic.data() + q_size, H0, D + A, dims);
    return std::sqrt((a * a + b * b) / 2.0);
  };
  GroupScores out;
  out.start_actor = norm_per_input(state.actor.data(), H0, D, start_dims);
  out.start_critic = critic_norm(start_dims);
  for (size_t i = 0; i < groups.size(); ++i) {
    GroupScore gs;
    gs.group = groups[i].name;
    gs.dims = static_cast<int>(group_dims[i].size());
    gs.actor = norm_per_input(state.actor.data(), H0, D, group_dims[i]);
    gs.critic = critic_norm(group_dims[i]);
    out.groups.push_back(gs);
  }
  Relate(out, threshold);
  return out;
}

SearchResult ThresholdSelection(const GroupScores& s, const SpaceSpec& start,
                               const std::vector<ChannelGroupSpec>& groups) {
  SearchResult res;
  res.best = start;
  res.best_score = 1.0;
  SearchStep first;
  first.index = 0;
  first.space = start.ToString();
  first.score = 1.0;
  first.accepted = true;
  first.best_after = first.space;
  res.steps.push_back(first);
  for (size_t i = 0; i < s.groups.size(); ++i) {
    SearchStep st;
    st.index = static_cast<int>(i) + 1;
    st.group = s.groups[i].group;
    SpaceSpec cand = FullSpace(res.best, {groups.at(i)});
    st.space = cand.ToString();
    st.score = s.groups[i].relative_actor;
    st.accepted = s.groups[i].selected;
    if (st.accepted) {
      res.best = cand;
      res.selected_groups.push_back(st.group);
    }
    st.best_after = res.best.ToString();
    res.steps.push_back(st);
  }
  return res;
}

}  // namespace obspace
