#include "obspace/rl/lockstep.h"

#include <vector>

namespace obspace {

int64_t LearnLockstep(std::span<const LockstepMember> members) {
  std::vector<const LockstepMember*> active;
  int64_t steps = 0;
  for (const LockstepMember& m : members) {
    m.learner->set_progress(false);
    m.learner->BeginLearn(m.callback);
    steps -= m.learner->steps_done();
    active.push_back(&m);
  }
  while (!active.empty()) {
    size_t keep = 0;
    for (const LockstepMember* m : active) {
      if (m->learner->Step(m->callback)) active[keep++] = m;
    }
    active.resize(keep);
  }
  for (const LockstepMember& m : members) {
    m.learner->EndLearn(m.callback);
    steps += m.learner->steps_done();
  }
  return steps;
}

bool LockstepCompatible(const TrainConfig& a, const TrainConfig& b) {
  return a.task == b.task && a.total_steps == b.total_steps && a.sac.backend == b.sac.backend;
}

}  // namespace obspace
