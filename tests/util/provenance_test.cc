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

}  // namespace
}  // namespace obspace
