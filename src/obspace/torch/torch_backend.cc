#include "obspace/torch/torch_backend.h"

#include <torch/torch.h>

#include <mutex>

#include "obspace/rl/backend.h"
#include "obspace/rl/runtime.h"
#include "obspace/torch/torch_sac.h"

namespace obspace {

void RegisterTorchBackend() {
  static std::once_flag once;
  std::call_once(once, [] {
    RegisterSacBackend("torch", [](const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed, int critic_obs_dim) {
      return std::make_unique<TorchSac>(cfg, obs_dim, act_dim, seed, critic_obs_dim);
    });
    AddRuntimeHook([](int threads) {
      at::set_num_threads(threads);
      at::globalContext().setFlushDenormal(true);
    });
  });
}

}  // namespace obspace
