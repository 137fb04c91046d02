#include "obspace/torch/torch_sac.h"

#include <ATen/CPUGeneratorImpl.h>
#include <cblas.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace obspace {
namespace {

constexpr double kLog2 = 0.69314718055994530942;
constexpr double kHalfLog2Pi = 0.91893853320467274178;

// Gathers (and registers) the parameters of a module list for an optimizer.
std::vector<torch::Tensor> Params(const torch::nn::Module& m) { return m.parameters(); }

void SetRequiresGrad(torch::nn::Module& m, bool on) {
  for (auto& p : m.parameters()) p.requires_grad_(on);
}

}  // namespace

MlpImpl::MlpImpl(int in, const std::vector<int>& hidden, int out) : final_linear(out > 0) {
  int prev = in;
  for (size_t i = 0; i < hidden.size(); ++i) {
    layers.push_back(register_module("fc" + std::to_string(i), torch::nn::Linear(prev, hidden[i])));
    prev = hidden[i];
  }
  if (out > 0) layers.push_back(register_module("out", torch::nn::Linear(prev, out)));
}

torch::Tensor MlpImpl::forward(torch::Tensor x) {
  const size_t n_hidden = layers.size() - (final_linear ? 1 : 0);
  for (size_t i = 0; i < n_hidden; ++i) x = torch::relu(layers[i]->forward(x));
  if (final_linear) x = layers.back()->forward(x);
  return x;
}

ActorImpl::ActorImpl(int obs_dim, const std::vector<int>& hidden, int act_dim, double dropout_rate,
                     double lo, double hi)
    : dropout(dropout_rate), log_std_min(lo), log_std_max(hi) {
  trunk = register_module("trunk", Mlp(obs_dim, hidden, 0));
  mu = register_module("mu", torch::nn::Linear(hidden.back(), act_dim));
  log_std = register_module("log_std", torch::nn::Linear(hidden.back(), act_dim));
}

std::pair<torch::Tensor, torch::Tensor> ActorImpl::forward(torch::Tensor obs, at::Generator& gen) {
  torch::Tensor keep;
  if (is_training() && dropout > 0.0) {
    // Inverted dropout on the input layer, drawn from the learner's generator
    // so that runs are reproducible.
    keep = torch::empty_like(obs).bernoulli_(1.0 - dropout, gen);
  }
  return ForwardMasked(obs, keep);
}

std::pair<torch::Tensor, torch::Tensor> ActorImpl::ForwardMasked(torch::Tensor obs, const torch::Tensor& keep) {
  if (keep.defined()) obs = obs * keep / (1.0 - dropout);
  auto h = trunk->forward(obs);
  return {mu->forward(h), torch::clamp(log_std->forward(h), log_std_min, log_std_max)};
}

namespace {

// Tanh-squashed reparameterized sample from (mean, log_std) with noise eps.
std::pair<torch::Tensor, torch::Tensor> Squash(const torch::Tensor& mean, const torch::Tensor& ls,
                                               const torch::Tensor& eps) {
  auto u = mean + ls.exp() * eps;  // reparameterization: gradients flow through mean and std
  auto a = torch::tanh(u);
  // log N(u; mean, std) summed over action dims, minus log|d tanh/du| written
  // stably as 2 (log 2 - u - softplus(-2u)) instead of log(1 - tanh(u)^2 + eps).
  auto logp = (-0.5 * eps.pow(2) - ls - kHalfLog2Pi).sum(-1, true);
  logp = logp - (2.0 * (kLog2 - u - torch::softplus(-2.0 * u))).sum(-1, true);
  return {a, logp};
}

}  // namespace

std::pair<torch::Tensor, torch::Tensor> ActorImpl::Sample(torch::Tensor obs, at::Generator& gen) {
  auto [mean, ls] = forward(obs, gen);
  auto eps = at::randn(mean.sizes(), gen, mean.options());
  return Squash(mean, ls, eps);
}

std::pair<torch::Tensor, torch::Tensor> ActorImpl::SampleWithNoise(torch::Tensor obs, const torch::Tensor& keep,
                                                                   const torch::Tensor& eps) {
  auto [mean, ls] = ForwardMasked(obs, keep);
  return Squash(mean, ls, eps);
}

TwinCriticImpl::TwinCriticImpl(int obs_dim, int act_dim, const std::vector<int>& hidden) {
  q1 = register_module("q1", Mlp(obs_dim + act_dim, hidden, 1));
  q2 = register_module("q2", Mlp(obs_dim + act_dim, hidden, 1));
}

std::pair<torch::Tensor, torch::Tensor> TwinCriticImpl::forward(torch::Tensor obs, torch::Tensor act) {
  auto x = torch::cat({obs, act}, -1);
  return {q1->forward(x), q2->forward(x)};
}

TorchSac::TorchSac(const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed, int critic_obs_dim)
    : cfg_(cfg),
      obs_dim_(obs_dim),
      act_dim_(act_dim),
      critic_obs_dim_(critic_obs_dim > 0 ? critic_obs_dim : obs_dim),
      target_entropy_(cfg.target_entropy != 0.0 ? cfg.target_entropy : -static_cast<double>(act_dim)),
      gen_(at::make_generator<at::CPUGeneratorImpl>(seed ^ 0x5AC5AC5ACULL)) {
  // Network initialization draws from LibTorch's default generator.
  torch::manual_seed(seed);
  actor_ = Actor(obs_dim, cfg.hidden, act_dim, cfg.dropout, cfg.log_std_min, cfg.log_std_max);
  critic_ = TwinCritic(critic_obs_dim_, act_dim, cfg.hidden);
  // Target critics are separate modules with copied values (copying the
  // holder would only copy a pointer).
  critic_target_ = TwinCritic(critic_obs_dim_, act_dim, cfg.hidden);
  {
    torch::NoGradGuard ng;
    auto src = critic_->parameters();
    auto dst = critic_target_->parameters();
    for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
  }
  SetRequiresGrad(*critic_target_, false);
  // A fixed entropy coefficient (sac.ent_coef) is never updated.
  log_alpha_ = torch::full({1}, std::log(cfg.ent_coef ? *cfg.ent_coef : cfg.init_temperature))
                   .set_requires_grad(!cfg.ent_coef);
  const auto opt = torch::optim::AdamOptions(cfg.learning_rate);
  actor_opt_ = std::make_unique<torch::optim::Adam>(Params(*actor_), opt);
  critic_opt_ = std::make_unique<torch::optim::Adam>(Params(*critic_), opt);
  alpha_opt_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{log_alpha_}, opt);
  RefreshActorViews();
}

void TorchSac::RefreshActorViews() {
  auto view = [](torch::nn::Linear& l) {
    return LayerView{l->weight.data_ptr<float>(), l->bias.data_ptr<float>(),
                     static_cast<int>(l->weight.size(1)), static_cast<int>(l->weight.size(0))};
  };
  trunk_views_.clear();
  size_t widest = obs_dim_;
  for (auto& l : actor_->trunk->layers) {
    trunk_views_.push_back(view(l));
    widest = std::max<size_t>(widest, trunk_views_.back().out);
  }
  mu_view_ = view(actor_->mu);
  log_std_view_ = view(actor_->log_std);
  h0_.assign(widest, 0.0f);
  h1_.assign(widest, 0.0f);
  mean_.assign(act_dim_, 0.0f);
  logstd_.assign(act_dim_, 0.0f);
}

void TorchSac::Act(std::span<const float> obs, bool deterministic, Rng& rng, std::span<float> action) {
  // One observation through the actor with sgemv: LibTorch's per-op overhead
  // (~10 ops x several us) would cost more than the arithmetic.
  const float* x = obs.data();
  float* out = h0_.data();
  for (const LayerView& l : trunk_views_) {
    std::copy_n(l.b, l.out, out);
    cblas_sgemv(CblasRowMajor, CblasNoTrans, l.out, l.in, 1.0f, l.w, l.in, x, 1, 1.0f, out, 1);
    for (int i = 0; i < l.out; ++i) out[i] = out[i] > 0.0f ? out[i] : 0.0f;
    x = out;
    out = (out == h0_.data()) ? h1_.data() : h0_.data();
  }
  for (const LayerView* l : {&mu_view_, &log_std_view_}) {
    float* y = (l == &mu_view_) ? mean_.data() : logstd_.data();
    std::copy_n(l->b, l->out, y);
    cblas_sgemv(CblasRowMajor, CblasNoTrans, l->out, l->in, 1.0f, l->w, l->in, x, 1, 1.0f, y, 1);
  }
  for (int i = 0; i < act_dim_; ++i) {
    double u = mean_[i];
    if (!deterministic) {
      const double ls = std::clamp<double>(logstd_[i], cfg_.log_std_min, cfg_.log_std_max);
      u += std::exp(ls) * rng.Normal();
    }
    action[i] = static_cast<float>(std::tanh(u));
  }
}

std::pair<torch::Tensor, torch::Tensor> TorchSac::ActorForwardEval(torch::Tensor obs) {
  torch::NoGradGuard ng;
  const bool was_training = actor_->is_training();
  actor_->eval();
  auto out = actor_->forward(obs, gen_);
  actor_->train(was_training);
  return out;
}

UpdateStats TorchSac::Update(const Batch& batch) {
  // The update's random draws, in the order the samples use them: dropout
  // keep mask (only with dropout) and eps for next_obs, then for obs.
  const int64_t B = batch.size;
  const auto opts = torch::TensorOptions().dtype(torch::kFloat32);
  const bool drop = cfg_.dropout > 0.0;
  torch::Tensor mask_next, mask_cur;
  if (drop) mask_next = torch::empty({B, obs_dim_}, opts).bernoulli_(1.0 - cfg_.dropout, gen_);
  const torch::Tensor eps_next = at::randn({B, act_dim_}, gen_, opts);
  if (drop) mask_cur = torch::empty({B, obs_dim_}, opts).bernoulli_(1.0 - cfg_.dropout, gen_);
  const torch::Tensor eps_cur = at::randn({B, act_dim_}, gen_, opts);
  return UpdateCore(batch, mask_next, eps_next, mask_cur, eps_cur);
}

UpdateStats TorchSac::UpdateWithNoise(const Batch& batch, const UpdateNoise& noise) {
  const int64_t B = batch.size;
  const auto opts = torch::TensorOptions().dtype(torch::kFloat32);
  auto view = [&](const std::vector<float>& v, int64_t cols, const char* what) {
    if (static_cast<int64_t>(v.size()) != B * cols)
      throw std::invalid_argument(std::string("UpdateWithNoise: ") + what + " has " + std::to_string(v.size()) +
                                  " values, expected " + std::to_string(B * cols));
    return torch::from_blob(const_cast<float*>(v.data()), {B, cols}, opts);
  };
  const bool drop = cfg_.dropout > 0.0;
  const torch::Tensor mask_next = drop ? view(noise.mask_next, obs_dim_, "mask_next") : torch::Tensor();
  const torch::Tensor mask_cur = drop ? view(noise.mask_cur, obs_dim_, "mask_cur") : torch::Tensor();
  return UpdateCore(batch, mask_next, view(noise.eps_next, act_dim_, "eps_next"), mask_cur,
                    view(noise.eps_cur, act_dim_, "eps_cur"));
}

UpdateStats TorchSac::UpdateCore(const Batch& batch, const torch::Tensor& mask_next, const torch::Tensor& eps_next,
                                 const torch::Tensor& mask_cur, const torch::Tensor& eps_cur) {
  const int64_t B = batch.size;
  auto opts = torch::TensorOptions().dtype(torch::kFloat32);
  // Views of the gathered minibatch (no copy).
  auto obs = torch::from_blob(const_cast<float*>(batch.obs.data()), {B, obs_dim_}, opts);
  auto next_obs = torch::from_blob(const_cast<float*>(batch.next_obs.data()), {B, obs_dim_}, opts);
  if (batch.obs_dim != obs_dim_ || batch.act_dim != act_dim_ || batch.critic_width() != critic_obs_dim_)
    throw std::invalid_argument("TorchSac::Update: batch dimensions differ from the learner's");
  // The critics' observations (the actor's unless the critic is asymmetric).
  auto critic_obs = torch::from_blob(const_cast<float*>(batch.CriticObs()), {B, critic_obs_dim_}, opts);
  auto critic_next_obs = torch::from_blob(const_cast<float*>(batch.CriticNextObs()), {B, critic_obs_dim_}, opts);
  auto act = torch::from_blob(const_cast<float*>(batch.actions.data()), {B, act_dim_}, opts);
  auto rew = torch::from_blob(const_cast<float*>(batch.rewards.data()), {B, 1}, opts);
  auto term = torch::from_blob(const_cast<float*>(batch.terminated.data()), {B, 1}, opts);
  actor_->train();
  critic_->train();
  UpdateStats st;
  const auto alpha = log_alpha_.detach().exp();  // this update's entropy coefficient
  st.alpha = alpha.item<float>();

  // 1. TD target from the target critics, without gradients. Terminations
  //    (not time-limit truncations) stop the bootstrap.
  torch::Tensor target_q;
  {
    torch::NoGradGuard ng;
    auto [next_a, next_logp] = actor_->SampleWithNoise(next_obs, mask_next, eps_next);
    auto [tq1, tq2] = critic_target_->forward(critic_next_obs, next_a);
    auto next_v = torch::min(tq1, tq2) - alpha * next_logp;
    target_q = rew + (1.0 - term) * cfg_.gamma * next_v;
  }

  // 2. Twin-Q loss (SB3: 0.5 * sum of the two MSEs).
  auto [q1, q2] = critic_->forward(critic_obs, act);
  auto critic_loss = 0.5 * (torch::mse_loss(q1, target_q) + torch::mse_loss(q2, target_q));
  critic_opt_->zero_grad();
  critic_loss.backward();
  critic_opt_->step();

  // 3. Actor loss through the updated critics; their parameters are frozen so
  //    no weight gradients are computed for them (only d/da flows back).
  SetRequiresGrad(*critic_, false);
  auto [a_pi, logp] = actor_->SampleWithNoise(obs, mask_cur, eps_cur);
  auto [qp1, qp2] = critic_->forward(critic_obs, a_pi);
  auto actor_loss = (alpha * logp - torch::min(qp1, qp2)).mean();
  actor_opt_->zero_grad();
  actor_loss.backward();
  actor_opt_->step();
  SetRequiresGrad(*critic_, true);

  // 4. Temperature: move log alpha so the policy entropy tracks the target
  // (skipped for a fixed entropy coefficient, sac.ent_coef).
  if (!cfg_.ent_coef) {
    auto alpha_loss = -(log_alpha_ * (logp.detach() + target_entropy_)).mean();
    alpha_opt_->zero_grad();
    alpha_loss.backward();
    alpha_opt_->step();
    st.alpha_loss = alpha_loss.item<float>();
  }

  // 5. Polyak averaging of the target critics.
  ++num_updates_;
  if (num_updates_ % cfg_.target_update_interval == 0) {
    torch::NoGradGuard ng;
    auto src = critic_->parameters();
    auto dst = critic_target_->parameters();
    for (size_t i = 0; i < src.size(); ++i) dst[i].mul_(1.0 - cfg_.tau).add_(src[i], cfg_.tau);
  }
  st.critic_loss = critic_loss.item<float>();
  st.actor_loss = actor_loss.item<float>();
  st.q_mean = q1.mean().item<float>();
  st.entropy = -logp.mean().item<float>();
  return st;
}

std::string TorchSac::GeneratorState() const {
  const torch::Tensor st = gen_.get_state().contiguous();  // uint8
  return std::string(reinterpret_cast<const char*>(st.data_ptr<uint8_t>()), st.numel());
}

void TorchSac::SetGeneratorState(const std::string& bytes) {
  const int64_t want = gen_.get_state().numel();
  if (static_cast<int64_t>(bytes.size()) != want) {
    throw std::invalid_argument("torch generator state must be " + std::to_string(want) + " bytes, got " +
                                std::to_string(bytes.size()));
  }
  auto t = torch::empty({want}, torch::kUInt8);
  std::memcpy(t.data_ptr<uint8_t>(), bytes.data(), bytes.size());
  gen_.set_state(t);
}

namespace {

// Parameters flattened in module order.
std::vector<float> FlatParams(const std::vector<torch::Tensor>& ps) {
  std::vector<float> out;
  for (const auto& p : ps) {
    const torch::Tensor c = p.detach().contiguous();
    out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  return out;
}

int64_t NumElements(const std::vector<torch::Tensor>& ps) {
  int64_t n = 0;
  for (const auto& p : ps) n += p.numel();
  return n;
}

void CheckSize(const std::vector<float>& v, int64_t n, const char* what) {
  if (static_cast<int64_t>(v.size()) != n)
    throw std::invalid_argument(std::string("SacState.") + what + " has " + std::to_string(v.size()) +
                                " values; this learner has " + std::to_string(n));
}

void SetFlatParams(const std::vector<torch::Tensor>& ps, const std::vector<float>& v, const char* what) {
  CheckSize(v, NumElements(ps), what);
  torch::NoGradGuard ng;
  int64_t off = 0;
  for (const auto& p : ps) {
    p.view(-1).copy_(torch::from_blob(const_cast<float*>(v.data()) + off, {p.numel()}, torch::kFloat32));
    off += p.numel();
  }
}

std::string StateKey(const torch::Tensor& p) { return c10::guts::to_string(p.unsafeGetTensorImpl()); }

// LibTorch's Adam keeps (step, exp_avg, exp_avg_sq) per parameter, created on
// its first step; a parameter without state exports as zeros with step 0.
AdamMoments ExportAdam(const torch::optim::Adam& opt, const std::vector<torch::Tensor>& ps) {
  AdamMoments a;
  a.m.reserve(NumElements(ps));
  a.v.reserve(NumElements(ps));
  for (const auto& p : ps) {
    const auto it = opt.state().find(StateKey(p));
    if (it == opt.state().end()) {
      a.m.insert(a.m.end(), p.numel(), 0.0f);
      a.v.insert(a.v.end(), p.numel(), 0.0f);
      continue;
    }
    const auto& st = static_cast<const torch::optim::AdamParamState&>(*it->second);
    a.step = std::max(a.step, st.step());
    const torch::Tensor m = st.exp_avg().contiguous(), v = st.exp_avg_sq().contiguous();
    a.m.insert(a.m.end(), m.data_ptr<float>(), m.data_ptr<float>() + m.numel());
    a.v.insert(a.v.end(), v.data_ptr<float>(), v.data_ptr<float>() + v.numel());
  }
  return a;
}

void ImportAdam(torch::optim::Adam& opt, const std::vector<torch::Tensor>& ps, const AdamMoments& a,
                const char* what) {
  CheckSize(a.m, NumElements(ps), what);
  CheckSize(a.v, NumElements(ps), what);
  int64_t off = 0;
  for (const auto& p : ps) {
    const std::string key = StateKey(p);
    if (a.step == 0) {
      opt.state().erase(key);  // as before the first step
    } else {
      auto st = std::make_unique<torch::optim::AdamParamState>();
      st->step(a.step);
      auto chunk = [&](const std::vector<float>& v) {
        return torch::from_blob(const_cast<float*>(v.data()) + off, p.sizes(), torch::kFloat32).clone();
      };
      st->exp_avg(chunk(a.m));
      st->exp_avg_sq(chunk(a.v));
      opt.state()[key] = std::move(st);
    }
    off += p.numel();
  }
}

}  // namespace

SacState TorchSac::ExportState() const {
  SacState s;
  const auto ap = actor_->parameters(), cp = critic_->parameters();
  s.actor = FlatParams(ap);
  s.critic = FlatParams(cp);
  s.critic_target = FlatParams(critic_target_->parameters());
  s.actor_opt = ExportAdam(*actor_opt_, ap);
  s.critic_opt = ExportAdam(*critic_opt_, cp);
  s.log_alpha = log_alpha_.item<float>();
  s.alpha_opt = ExportAdam(*alpha_opt_, {log_alpha_});
  s.num_updates = num_updates_;
  return s;
}

void TorchSac::ImportState(const SacState& s) {
  const auto ap = actor_->parameters(), cp = critic_->parameters();
  SetFlatParams(ap, s.actor, "actor");
  SetFlatParams(cp, s.critic, "critic");
  SetFlatParams(critic_target_->parameters(), s.critic_target, "critic_target");
  ImportAdam(*actor_opt_, ap, s.actor_opt, "actor_opt");
  ImportAdam(*critic_opt_, cp, s.critic_opt, "critic_opt");
  {
    torch::NoGradGuard ng;
    log_alpha_.fill_(s.log_alpha);
  }
  ImportAdam(*alpha_opt_, {log_alpha_}, s.alpha_opt, "alpha_opt");
  num_updates_ = s.num_updates;
  RefreshActorViews();
}

}  // namespace obspace
