// Where a result came from: written into every checkpoint and policy.
#pragma once

#include <cstdint>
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

// One stretch of a run's training and the program that trained it: steps
// [from, to) under `line` (a ProvenanceLine). from < 0: where the stretch
// began is not known (a checkpoint written before 2026-12-18 names only the
// program that saved it last).
struct ProvenanceSegment {
  int64_t from = 0, to = 0;
  std::string line;
};

// Segments as checkpoint text, one per line ("<from> <to> <line>"), and
// back; ParseSegments throws std::invalid_argument naming a malformed line.
std::string SegmentsText(const std::vector<ProvenanceSegment>& segments);
std::vector<ProvenanceSegment> ParseSegments(const std::string& text);
// Appends `s`, merged into the last segment when it has the same line.
void AppendSegment(std::vector<ProvenanceSegment>& segments, ProvenanceSegment s);

// A trial record's provenance from the segments of its run (oldest first,
// at least one): the last segment's line when every segment has it (a run
// trained by one program, the usual case), else that line followed by
// " | steps A-B: <line>" for each earlier segment ("steps up to B" where A
// is not known), oldest first.
std::string ProvenanceRecord(const std::vector<ProvenanceSegment>& segments);
// Each program's line of a record: the line itself for a one-program
// record, the last program's first for a resumed one; {} for "".
std::vector<std::string> ProvenanceLines(const std::string& record);

// The BLAS part of a ProvenanceLine (what follows "MuJoCo ...; ", with the
// "; GEMM <kernel> <precision> <isa>" of a fused run on oneDNN), "" when the
// line has none (an empty provenance: a trial trained before 2026-12-17).
// Of a record with several programs: the last program's.
std::string ProvenanceBlas(const std::string& line);

// When some of `lines` (the provenance of finished trials) name BLAS kernels
// other than `current_blas` (a GEMM part left out), one line saying how many and which, and that
// new trials will not repeat their numbers bit for bit (OpenBLAS's kernels
// round sums by core: docs/reproduction.md, "Numerics"); "" otherwise.
// Lines without a BLAS part, or with an unknown one, are not counted; a
// resumed run counts when any of its programs used other kernels.
std::string BlasMismatchWarning(const std::vector<std::string>& lines, const std::string& current_blas);

}  // namespace obspace
