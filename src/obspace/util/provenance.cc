#include "obspace/util/provenance.h"

#include <dlfcn.h>
#include <mujoco/mujoco.h>
#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <map>

#ifndef OBSPACE_GIT_COMMIT
#define OBSPACE_GIT_COMMIT "unknown"
#endif
#ifndef OBSPACE_VERSION
#define OBSPACE_VERSION "unknown"
#endif

namespace obspace {

Provenance CurrentProvenance() {
  Provenance p;
  p.obspace = OBSPACE_VERSION;
  p.commit = OBSPACE_GIT_COMMIT;
  p.mujoco = mj_versionString();
  using ConfigFn = char* (*)();
  auto get_config = reinterpret_cast<ConfigFn>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
  // openblas_get_config() names itself ("OpenBLAS 0.3.21 DYNAMIC_ARCH ...").
  p.blas = get_config ? std::string(get_config()) : "unknown";
  if (get_config && p.blas.rfind("OpenBLAS", 0) != 0) p.blas = "OpenBLAS " + p.blas;
  return p;
}

std::string ProvenanceYaml(const Provenance& p) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "obspace" << YAML::Value << p.obspace << YAML::Key << "commit" << YAML::Value
    << p.commit << YAML::Key << "mujoco" << YAML::Value << p.mujoco << YAML::Key << "blas" << YAML::Value << p.blas
    << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string ProvenanceLine(const Provenance& p) {
  std::string line = "obspace " + p.obspace + " (" + p.commit + "); MuJoCo " + p.mujoco + "; " + p.blas;
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  return line;
}

std::string ProvenanceBlas(const std::string& line) {
  const size_t mj = line.find("; MuJoCo ");
  if (mj == std::string::npos) return "";
  const size_t sep = line.find("; ", mj + 2);
  if (sep == std::string::npos) return "";
  std::string blas = line.substr(sep + 2);
  // Lines written before f48aec8 named the library twice ("OpenBLAS OpenBLAS 0.3.21 ...").
  if (blas.rfind("OpenBLAS OpenBLAS ", 0) == 0) blas.erase(0, 9);
  return blas;
}

std::string BlasMismatchWarning(const std::vector<std::string>& lines, const std::string& current_blas) {
  std::map<std::string, int> other;
  int n = 0;
  for (const std::string& line : lines) {
    const std::string blas = ProvenanceBlas(line);
    if (blas.empty() || blas == "unknown" || blas == current_blas) continue;
    ++other[blas];
    ++n;
  }
  if (n == 0) return "";
  std::string names;
  for (const auto& [blas, count] : other) names += (names.empty() ? "" : ", ") + fmt::format("'{}' ({})", blas, count);
  return fmt::format(
      "{} finished trial{} of this store {} trained with other BLAS kernels than this process's '{}': {}; new trials "
      "will not repeat their numbers bit for bit (set OPENBLAS_CORETYPE as they had it: docs/reproduction.md, "
      "Numerics)",
      n, n == 1 ? "" : "s", n == 1 ? "was" : "were", current_blas, names);
}

}  // namespace obspace
