// A training callback that stops a run after a given step, as the end of a
// session does (tests of checkpoints and resumes).
#pragma once

#include <cstdint>

#include "obspace/rl/callbacks.h"

namespace obspace {

class StopAt : public TrainCallback {
 public:
  explicit StopAt(int64_t at) : at_(at) {}
  bool OnStep(int64_t step) override { return step < at_; }

 private:
  int64_t at_;
};

}  // namespace obspace
