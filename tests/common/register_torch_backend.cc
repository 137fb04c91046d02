// Linked into every test binary: the LibTorch backend is registered before
// any test runs, so tests can build "torch" backends by name.
#include "obspace/torch/torch_backend.h"

namespace {
const bool kRegistered = (obspace::RegisterTorchBackend(), true);
}  // namespace
