// Child processes bound to their parent (the local pools of `run` and `search`).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace obspace {

// Starts `exe` with `args` (args[0] is the program name) in a child process
// whose stdout and stderr are appended to `log_path`. The child is killed
// when this process dies (PR_SET_PDEATHSIG), so an interrupted pool never
// leaves a trial running beside its rerun. Throws if fork fails.
pid_t SpawnBoundChild(const std::string& exe, const std::vector<std::string>& args, const std::string& log_path);

// Runs `args` (args[0] is looked up on PATH) to its end with stdout and
// stderr written to `log_path`; returns its exit status (127: could not be
// started, 128 + n: killed by signal n).
int RunToEnd(const std::vector<std::string>& args, const std::string& log_path);

// Path of the running executable (/proc/self/exe).
std::string SelfExecutable();

}  // namespace obspace
