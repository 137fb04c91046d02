#include "obspace/rl/sac_init.h"

#include <cmath>
#include <random>
#include <vector>

namespace obspace {
namespace {

// LibTorch's CPU generator and float uniform_, for one Linear layer at a time.
class TorchLikeInit {
 public:
  explicit TorchLikeInit(uint64_t seed) : engine_(static_cast<uint32_t>(seed)) {}

  // Appends a Linear(in, out)'s weight (row-major [out x in]) and bias.
  void Linear(int in, int out, std::vector<float>* params) {
    // kaiming_uniform_(w, a = sqrt(5)): gain sqrt(2 / (1 + a^2)), std gain / sqrt(fan_in), bound sqrt(3) std.
    const double gain = std::sqrt(2.0 / (1.0 + std::pow(std::sqrt(5.0), 2)));
    const double w_bound = std::sqrt(3.0) * (gain / std::sqrt(static_cast<double>(in)));
    Uniform(static_cast<size_t>(in) * out, -w_bound, w_bound, params);
    const double b_bound = 1.0 / std::sqrt(static_cast<double>(in));
    Uniform(static_cast<size_t>(out), -b_bound, b_bound, params);
  }

  // An Mlp(in, hidden, out): hidden Linear layers, then the output layer if out > 0.
  void Mlp(int in, const std::vector<int>& hidden, int out, std::vector<float>* params) {
    int prev = in;
    for (int h : hidden) {
      Linear(prev, h, params);
      prev = h;
    }
    if (out > 0) Linear(prev, out, params);
  }

 private:
  void Uniform(size_t n, double from_d, double to_d, std::vector<float>* out) {
    const float from = static_cast<float>(from_d), to = static_cast<float>(to_d);
    // LibTorch's dist_acctype<float> is double on the CPU: the product and
    // sum are in double (to - from stays a float difference), then rounded.
    constexpr uint32_t kMask = (1u << 24) - 1;
    constexpr double kDivisor = 1.0 / static_cast<double>(1u << 24);
    for (size_t i = 0; i < n; ++i) {
      const double x = static_cast<double>(engine_() & kMask) * kDivisor;
      out->push_back(static_cast<float>(x * (to - from) + from));
    }
  }

  std::mt19937 engine_;
};

}  // namespace

SacState InitialSacState(const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed, int critic_obs_dim) {
  const int critic_in = (critic_obs_dim > 0 ? critic_obs_dim : obs_dim) + act_dim;
  TorchLikeInit init(seed);
  SacState s;
  const int last = cfg.hidden.back();
  init.Mlp(obs_dim, cfg.hidden, 0, &s.actor);
  init.Linear(last, act_dim, &s.actor);  // mu
  init.Linear(last, act_dim, &s.actor);  // log_std
  init.Mlp(critic_in, cfg.hidden, 1, &s.critic);  // q1
  init.Mlp(critic_in, cfg.hidden, 1, &s.critic);  // q2
  s.critic_target = s.critic;
  s.actor_opt.m.assign(s.actor.size(), 0.0f);
  s.actor_opt.v.assign(s.actor.size(), 0.0f);
  s.critic_opt.m.assign(s.critic.size(), 0.0f);
  s.critic_opt.v.assign(s.critic.size(), 0.0f);
  s.log_alpha = static_cast<float>(std::log(cfg.ent_coef ? *cfg.ent_coef : cfg.init_temperature));
  s.alpha_opt.m.assign(1, 0.0f);
  s.alpha_opt.v.assign(1, 0.0f);
  return s;
}

}  // namespace obspace
