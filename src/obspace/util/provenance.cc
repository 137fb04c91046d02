#include "obspace/util/provenance.h"

#include <dlfcn.h>
#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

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

}  // namespace obspace
