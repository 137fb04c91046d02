// Test helpers for SAC backends: random minibatches and checkpoint round
// trips through an in-memory obspace archive.
#pragma once

#include <string>

#include "obspace/rl/backend.h"
#include "obspace/rl/replay_buffer.h"
#include "obspace/rl/sac_archive.h"
#include "obspace/util/tensor_archive.h"
#include "obspace/util/rng.h"

namespace obspace::testing_util {

// A random minibatch of b rows with about 10% terminations; critic > 0 adds
// the critic's own observations of that width (an asymmetric critic).
inline Batch RandomBatch(Rng& rng, int b, int obs, int act, int critic = 0) {
  Batch batch;
  batch.Resize(b, obs, act, critic);
  for (float& v : batch.obs) v = static_cast<float>(rng.Normal());
  for (float& v : batch.next_obs) v = static_cast<float>(rng.Normal());
  for (float& v : batch.critic_obs) v = static_cast<float>(rng.Normal());
  for (float& v : batch.critic_next_obs) v = static_cast<float>(rng.Normal());
  for (float& v : batch.actions) v = static_cast<float>(rng.Uniform(-1.0, 1.0));
  for (float& v : batch.rewards) v = static_cast<float>(rng.Normal());
  for (float& v : batch.terminated) v = rng.Uniform01() < 0.1 ? 1.0f : 0.0f;
  return batch;
}

inline std::string SaveToString(const SacBackend& b) {
  TensorArchive ar("checkpoint");
  PutBackend(ar, b);
  return ar.Serialize();
}

inline void LoadFromString(SacBackend& b, const std::string& bytes) {
  GetBackend(TensorArchive::Parse(bytes, "(in memory)"), b);
}

}  // namespace obspace::testing_util
