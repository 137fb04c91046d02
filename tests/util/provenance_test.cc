// Provenance: what every checkpoint and trial record says about the program.
#include "obspace/util/provenance.h"

#include <gtest/gtest.h>

#include <string>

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

}  // namespace
}  // namespace obspace
