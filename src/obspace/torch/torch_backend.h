// The LibTorch backend as an optional part: programs built with LibTorch
// (obspace-torch, the tests, sac_bench) call RegisterTorchBackend() once
// before training; the default obspace binary never loads LibTorch.
#pragma once

namespace obspace {

// Registers SAC backend "torch" (TorchSac) and a runtime hook that sets
// LibTorch's intra-op threads and flushes its denormals. Idempotent.
void RegisterTorchBackend();

}  // namespace obspace
