// Provenance: what every checkpoint and trial record says about the program.
#include "obspace/util/provenance.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace obspace {
namespace {

TEST(Provenance, NamesVersionCommitMujocoAndBlasOnce) {
  const Provenance p = CurrentProvenance();
  EXPECT_FALSE(p.obspace.empty());
  EXPECT_FALSE(p.commit.empty());
  EXPECT_EQ(p.mujoco.rfind("2.", 0), 0u) << p.mujoco;
  EXPECT_EQ(p.blas.find("OpenBLAS OpenBLAS"), std::string::npos) << p.blas;
  const std::string line = ProvenanceLine(p);
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  EXPECT_EQ(line.rfind("obspace " + p.obspace + " (" + p.commit + "); MuJoCo ", 0), 0u) << line;
}

TEST(Provenance, BlasPartOfALine) {
  const Provenance p = CurrentProvenance();
  EXPECT_EQ(ProvenanceBlas(ProvenanceLine(p)), p.blas);
  EXPECT_EQ(ProvenanceBlas(""), "");
  EXPECT_EQ(ProvenanceBlas("obspace 0.1.0 (abc); MuJoCo 2.2.2; OpenBLAS 0.3.21 Haswell"), "OpenBLAS 0.3.21 Haswell");
  // As the records of 9a75c15 say it (the library named twice): the same kernels.
  EXPECT_EQ(ProvenanceBlas("obspace 0.1.0 (9a75c15eb65e); MuJoCo 2.2.2; OpenBLAS OpenBLAS 0.3.21 Haswell"),
            "OpenBLAS 0.3.21 Haswell");
}

TEST(Provenance, WarnsOnlyWhenFinishedTrialsUsedOtherKernels) {
  const std::string haswell = "OpenBLAS 0.3.21 DYNAMIC_ARCH Haswell", cooper = "OpenBLAS 0.3.21 DYNAMIC_ARCH Cooperlake";
  const std::string line_h = "obspace 0.1.0 (abc); MuJoCo 2.2.2; " + haswell;
  const std::string line_c = "obspace 0.1.0 (def); MuJoCo 2.2.2; " + cooper;
  EXPECT_EQ(BlasMismatchWarning({}, haswell), "");
  EXPECT_EQ(BlasMismatchWarning({line_h, line_h, ""}, haswell), "");  // empty = not recorded: not counted
  const std::string w = BlasMismatchWarning({line_h, line_c, line_c, ""}, haswell);
  EXPECT_NE(w.find("2 finished trials"), std::string::npos) << w;
  EXPECT_NE(w.find("'" + cooper + "' (2)"), std::string::npos) << w;
  EXPECT_NE(w.find("'" + haswell + "'"), std::string::npos) << w;
  EXPECT_EQ(w.find('\n'), std::string::npos) << w;
}

TEST(Provenance, SegmentsRoundTripAndMergeWhenOneProgramGoesOn) {
  std::vector<ProvenanceSegment> s;
  AppendSegment(s, {0, 100, "A"});
  AppendSegment(s, {100, 250, "A"});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].to, 250);
  AppendSegment(s, {250, 400, "obspace 0.1.0 (b); MuJoCo 2.2.2; OpenBLAS 0.3.21 Haswell"});
  const std::vector<ProvenanceSegment> back = ParseSegments(SegmentsText(s));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].from, 250);
  EXPECT_EQ(back[1].to, 400);
  EXPECT_EQ(back[1].line, s[1].line);
  EXPECT_TRUE(ParseSegments("").empty());
  for (const std::string bad : {"x 1 A\n", "1 2\n", "5 2 A\n", "1 2A\n"}) {
    try {
      ParseSegments(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("valid:"), std::string::npos) << e.what();
    }
  }
}

TEST(Provenance, RecordOfAResumedRunNamesEachProgram) {
  const std::string h = "obspace 0.1.0 (abc); MuJoCo 2.2.2; OpenBLAS 0.3.21 Haswell";
  const std::string c = "obspace 0.1.0 (def); MuJoCo 2.2.2; OpenBLAS 0.3.21 Cooperlake";
  EXPECT_EQ(ProvenanceRecord({}), "");
  EXPECT_EQ(ProvenanceRecord({{0, 10, h}}), h);
  EXPECT_EQ(ProvenanceRecord({{-1, 10, h}, {10, 20, h}}), h);  // unmerged but one program: plain
  const std::string r = ProvenanceRecord({{-1, 10, c}, {10, 20, h}, {20, 30, c}});
  EXPECT_EQ(r, c + " | steps up to 10: " + c + " | steps 10-20: " + h);
  EXPECT_EQ(ProvenanceLines(r), (std::vector<std::string>{c, c, h}));
  EXPECT_EQ(ProvenanceLines(h), std::vector<std::string>{h});
  EXPECT_TRUE(ProvenanceLines("").empty());
  // The BLAS of a record is its last program's; the warning counts a run
  // when any of its programs used other kernels, once.
  EXPECT_EQ(ProvenanceBlas(r), "OpenBLAS 0.3.21 Cooperlake");
  const std::string mixed = ProvenanceRecord({{0, 10, c}, {10, 20, h}});
  EXPECT_EQ(ProvenanceBlas(mixed), "OpenBLAS 0.3.21 Haswell");
  const std::string w = BlasMismatchWarning({mixed, h}, "OpenBLAS 0.3.21 Haswell");
  EXPECT_NE(w.find("1 finished trial "), std::string::npos) << w;
  EXPECT_EQ(BlasMismatchWarning({r}, "OpenBLAS 0.3.21 Cooperlake").find("1 finished trial "), 0u);
}

}  // namespace
}  // namespace obspace
