// Built with the obs room's include folders, it must not compile: rl/ is a
// layer above obs/ (the rooms_enforced test expects this error).
#include "obspace/rl/learner.h"

int obspace_rooms_upward() { return 0; }
