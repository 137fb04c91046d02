#include "obspace/rl/backend.h"

#include <map>
#include <mutex>
#include <stdexcept>

#include "obspace/rl/fused_sac.h"

namespace obspace {
namespace {

std::mutex& RegistryMutex() {
  static std::mutex m;
  return m;
}

std::map<std::string, SacBackendFactory>& Registry() {
  static std::map<std::string, SacBackendFactory> r;
  return r;
}

}  // namespace

void RegisterSacBackend(const std::string& name, SacBackendFactory factory) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  Registry()[name] = std::move(factory);
}

bool SacBackendAvailable(const std::string& name) {
  if (name == "fused") return true;
  std::lock_guard<std::mutex> lock(RegistryMutex());
  return Registry().count(name) > 0;
}

std::unique_ptr<SacBackend> MakeSacBackend(const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed,
                                           int critic_obs_dim) {
  if (cfg.backend == "fused") return std::make_unique<FusedSac>(cfg, obs_dim, act_dim, seed, critic_obs_dim);
  SacBackendFactory make;
  {
    std::lock_guard<std::mutex> lock(RegistryMutex());
    const auto it = Registry().find(cfg.backend);
    if (it != Registry().end()) make = it->second;
  }
  if (make) return make(cfg, obs_dim, act_dim, seed, critic_obs_dim);
  if (cfg.backend == "torch") {
    throw std::invalid_argument(
        "SAC backend 'torch' (LibTorch) is not in this program; run obspace-torch, built beside obspace, "
        "or use the default backend 'fused'");
  }
  throw std::invalid_argument("unknown SAC backend '" + cfg.backend + "'; valid backends: fused, torch");
}

}  // namespace obspace
