#include "obspace/sim/model.h"

#include <spdlog/spdlog.h>

#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace obspace {
namespace {

[[noreturn]] void ThrowingError(const char* msg) {
  // mju_error must not return; an exception unwinds to the caller instead of
  // MuJoCo's default exit(1).
  throw std::runtime_error(std::string("MuJoCo error: ") + msg);
}

void LogWarning(const char* msg) { spdlog::warn("MuJoCo: {}", msg); }

// MuJoCo's compiler errors span several lines; errors here are one line.
std::string OneLine(const char* text) {
  if (!text[0]) return "unknown MuJoCo error";
  std::string out;
  for (const char* p = text; *p; ++p) {
    if (*p == '\n') {
      if (p[1]) out += "; ";
    } else {
      out += *p;
    }
  }
  return out;
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = LogWarning;
    mju_user_error = ThrowingError;
  });
}

std::string MujocoVersion() { return mj_versionString(); }

ModelPtr LoadModelFromFile(const std::string& path) {
  InstallMujocoHandlers();
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error("cannot load MJCF model '" + path + "': file does not exist");
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) {
    throw std::runtime_error("cannot load MJCF model '" + path + "': " +
                             OneLine(error));
  }
  return ModelPtr(m, MjModelDeleter{});
}

ModelPtr LoadModelFromString(std::string_view xml, std::string_view name) {
  InstallMujocoHandlers();
  // mjVFS holds fixed-size name tables (~2 MB): keep it on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  std::string fname(name);
  if (mj_makeEmptyFileVFS(vfs.get(), fname.c_str(), static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("cannot create in-memory file for MJCF model '" + fname + "'");
  }
  int idx = mj_findFileVFS(vfs.get(), fname.c_str());
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(fname.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) {
    throw std::runtime_error("cannot load MJCF model '" + fname + "': " +
                             OneLine(error));
  }
  return ModelPtr(m, MjModelDeleter{});
}

DataPtr MakeData(const mjModel* m) {
  mjData* d = mj_makeData(m);
  if (d == nullptr) throw std::runtime_error("MuJoCo could not allocate mjData");
  return DataPtr(d);
}

}  // namespace obspace
