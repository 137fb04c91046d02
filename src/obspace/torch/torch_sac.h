// SAC with automatic entropy adjustment on LibTorch (CPU).
#pragma once

#include <torch/torch.h>

#include <vector>

#include "obspace/rl/backend.h"

namespace obspace {

// ReLU MLP: Linear layers of `hidden` sizes with ReLU after each, then a final
// Linear to `out` when out > 0.
struct MlpImpl : torch::nn::Module {
  MlpImpl(int in, const std::vector<int>& hidden, int out);
  torch::Tensor forward(torch::Tensor x);
  std::vector<torch::nn::Linear> layers;
  bool final_linear = false;
};
TORCH_MODULE(Mlp);

// Squashed-Gaussian actor: trunk -> (mean, log_std), with optional dropout on
// its input layer while training.
struct ActorImpl : torch::nn::Module {
  ActorImpl(int obs_dim, const std::vector<int>& hidden, int act_dim, double dropout, double log_std_min,
            double log_std_max);
  // (mean, log_std clamped). `gen` drives the dropout mask in train mode.
  std::pair<torch::Tensor, torch::Tensor> forward(torch::Tensor obs, at::Generator& gen);
  // The same with a given keep mask (0/1, like obs; undefined = no dropout).
  std::pair<torch::Tensor, torch::Tensor> ForwardMasked(torch::Tensor obs, const torch::Tensor& keep);
  // Reparameterized sample: (tanh action, log prob with the tanh correction).
  std::pair<torch::Tensor, torch::Tensor> Sample(torch::Tensor obs, at::Generator& gen);
  // The same with given noise: keep mask (as in ForwardMasked) and eps ~ N(0,1), B x act_dim.
  std::pair<torch::Tensor, torch::Tensor> SampleWithNoise(torch::Tensor obs, const torch::Tensor& keep,
                                                          const torch::Tensor& eps);
  Mlp trunk{nullptr};
  torch::nn::Linear mu{nullptr}, log_std{nullptr};
  double dropout, log_std_min, log_std_max;
};
TORCH_MODULE(Actor);

// Twin Q networks on [obs, action].
struct TwinCriticImpl : torch::nn::Module {
  TwinCriticImpl(int obs_dim, int act_dim, const std::vector<int>& hidden);
  std::pair<torch::Tensor, torch::Tensor> forward(torch::Tensor obs, torch::Tensor act);
  Mlp q1{nullptr}, q2{nullptr};
};
TORCH_MODULE(TwinCritic);

class TorchSac final : public SacBackend {
 public:
  // critic_obs_dim > 0: the critics read Batch::critic_obs of that width (an
  // asymmetric critic); 0: the actor's observations.
  TorchSac(const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed, int critic_obs_dim = 0);

  void Act(std::span<const float> obs, bool deterministic, Rng& rng, std::span<float> action) override;
  UpdateStats Update(const Batch& batch) override;
  UpdateStats UpdateWithNoise(const Batch& batch, const UpdateNoise& noise) override;
  SacState ExportState() const override;
  void ImportState(const SacState& state) override;
  std::string GeneratorState() const override;
  void SetGeneratorState(const std::string& bytes) override;
  int64_t num_updates() const override { return num_updates_; }
  std::string name() const override { return "torch"; }

  // The LibTorch forward of the actor in eval mode (reference for Act's fast path).
  std::pair<torch::Tensor, torch::Tensor> ActorForwardEval(torch::Tensor obs);
  Actor& actor() { return actor_; }
  TwinCritic& critic() { return critic_; }
  TwinCritic& critic_target() { return critic_target_; }
  torch::Tensor& log_alpha() { return log_alpha_; }

 private:
  void RefreshActorViews();
  // The update proper, on noise tensors (keep masks undefined without dropout).
  UpdateStats UpdateCore(const Batch& batch, const torch::Tensor& mask_next, const torch::Tensor& eps_next,
                         const torch::Tensor& mask_cur, const torch::Tensor& eps_cur);

  SacConfig cfg_;
  int obs_dim_, act_dim_;
  int critic_obs_dim_;  // the critics' observation width (obs_dim_ unless asymmetric)
  double target_entropy_;
  at::Generator gen_;
  Actor actor_{nullptr};
  TwinCritic critic_{nullptr}, critic_target_{nullptr};
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_opt_, critic_opt_, alpha_opt_;
  int64_t num_updates_ = 0;
  // Fast single-observation path: raw views of the actor's parameters
  // (updated in place by Adam, so the views stay valid) and scratch buffers.
  struct LayerView { const float* w; const float* b; int in, out; };
  std::vector<LayerView> trunk_views_;
  LayerView mu_view_{}, log_std_view_{};
  std::vector<float> h0_, h1_, mean_, logstd_;
};

}  // namespace obspace
