// Checkpoint round trips of a SAC backend through an in-memory archive.
#pragma once

#include <torch/torch.h>

#include <sstream>
#include <string>

#include "obspace/rl/backend.h"

namespace obspace::testing_util {

inline std::string SaveToString(const SacBackend& b) {
  torch::serialize::OutputArchive ar;
  b.Save(ar);
  std::ostringstream out;
  ar.save_to(out);
  return out.str();
}

inline void LoadFromString(SacBackend& b, const std::string& bytes, bool actor_only = false) {
  std::istringstream in(bytes);
  torch::serialize::InputArchive ar;
  ar.load_from(in);
  if (actor_only) {
    b.LoadActor(ar);
  } else {
    b.Load(ar);
  }
}

}  // namespace obspace::testing_util
