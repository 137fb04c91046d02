// The paper's contact channel (RS+C): one touch sensor on each documented
// foot site (their placement and zero geom/mass effect are checked per task).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "obspace/tasks/registry.h"

namespace obspace {
namespace {

struct SiteCase {
  const char* task;
  std::vector<const char*> contact_sites;
};

class ContactSitesTest : public testing::TestWithParam<SiteCase> {};

TEST_P(ContactSitesTest, TouchSensorsOnTheDocumentedSites) {
  const auto task = TaskModel::Load(GetParam().task);
  const mjModel& m = task->model();
  for (const char* name : GetParam().contact_sites) {
    SCOPED_TRACE(name);
    const int site = mj_name2id(&m, mjOBJ_SITE, name);
    ASSERT_GE(site, 0);
    int sensors = 0;
    for (int s = 0; s < m.nsensor; ++s)
      sensors += m.sensor_type[s] == mjSENS_TOUCH && m.sensor_objid[s] == site;
    EXPECT_EQ(sensors, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Locomotion, ContactSitesTest,
    testing::Values(SiteCase{"hopper", {"foot_tip"}},
                    SiteCase{"walker2d", {"foot_toe", "foot_heel", "foot_left_toe", "foot_left_heel"}},
                    SiteCase{"half_cheetah", {"bfoot_tip", "ffoot_tip"}}),
    [](const testing::TestParamInfo<SiteCase>& info) { return std::string(info.param.task); });

}  // namespace
}  // namespace obspace
