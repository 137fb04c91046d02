// A SAC backend's state in an obspace archive (util/tensor_archive.h), the
// same for every backend: checkpoints and policies of either backend load
// into either.
#pragma once

#include <string>

#include "obspace/rl/backend.h"
#include "obspace/util/tensor_archive.h"

namespace obspace {

// Writes, under "backend/": the networks, targets, Adam moments and steps,
// log_alpha and update count (SacState, in LibTorch's parameter order), and
// the backend's generator as "backend/generator/<name>".
void PutBackend(TensorArchive& ar, const SacBackend& backend);

// Restores what PutBackend wrote. The generator is restored when the archive
// was written by a backend of the same kind; a backend of the other kind
// keeps its own stream. Throws ArchiveError for a missing entry and
// std::invalid_argument for networks of other sizes.
void GetBackend(const TensorArchive& ar, SacBackend& backend);

}  // namespace obspace
