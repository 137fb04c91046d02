// MuJoCo model loading and ownership (RAII for mjModel / mjData).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <string_view>

namespace obspace {

// Deleters so that unique_ptr / shared_ptr free MuJoCo objects correctly.
struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

using ModelPtr = std::shared_ptr<const mjModel>;
using DataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Loads an MJCF file. Throws std::runtime_error naming the path and carrying
// MuJoCo's own error text when the file is missing or invalid.
ModelPtr LoadModelFromFile(const std::string& path);

// Loads an MJCF document held in memory (inline test scenes, embedded models).
// `name` is used in error messages only.
ModelPtr LoadModelFromString(std::string_view xml, std::string_view name = "inline.xml");

// Allocates mjData for a model; throws if MuJoCo cannot allocate it.
DataPtr MakeData(const mjModel* m);

// Installs (once per process) a MuJoCo warning/error handler that routes
// MuJoCo's messages to the logger instead of stdout and MUJOCO_LOG.TXT, and
// turns mju_error into a C++ exception instead of exit().
void InstallMujocoHandlers();

// Returns the MuJoCo version string, e.g. "2.2.2".
std::string MujocoVersion();

}  // namespace obspace
