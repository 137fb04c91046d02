// Built with the obs room's include folders: its own headers and those of
// the rooms below it that CMakeLists.txt names (sim, util) are found.
#include "obspace/obs/space.h"
#include "obspace/sim/model.h"
#include "obspace/util/files.h"

int obspace_rooms_allowed() { return obspace::kMaxHistory; }
