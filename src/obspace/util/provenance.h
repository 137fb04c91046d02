// Where a result came from: written into every checkpoint and policy.
#pragma once

#include <string>
#include <vector>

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

// The BLAS part of a ProvenanceLine (what follows "MuJoCo ...; "), "" when the
// line has none (an empty provenance: a trial trained before 2026-12-17).
std::string ProvenanceBlas(const std::string& line);

// When some of `lines` (the provenance of finished trials) name BLAS kernels
// other than `current_blas`, one line saying how many and which, and that
// new trials will not repeat their numbers bit for bit (OpenBLAS's kernels
// round sums by core: docs/reproduction.md, "Numerics"); "" otherwise.
// Lines without a BLAS part, or with an unknown one, are not counted.
std::string BlasMismatchWarning(const std::vector<std::string>& lines, const std::string& current_blas);

}  // namespace obspace
