// Where a result came from: written into every checkpoint and policy.
#pragma once

#include <string>

namespace obspace {

struct Provenance {
  std::string obspace;  // version, e.g. "0.1.0"
  std::string commit;   // git commit the build was configured at ("+dirty" with local changes)
  std::string mujoco;   // mj_versionString()
  std::string blas;     // openblas_get_config(), or "unknown"
};

Provenance CurrentProvenance();

// As a small YAML map (obspace, commit, mujoco, blas).
std::string ProvenanceYaml(const Provenance& p);
// On one line, for trial records: "obspace 0.1.0 (abc1234); MuJoCo 2.2.2; OpenBLAS ...".
std::string ProvenanceLine(const Provenance& p);

}  // namespace obspace
