#include "obspace/tasks/task.h"

#include <stdexcept>
#include <string>

namespace obspace {

int RequireId(const mjModel& m, mjtObj type, std::string_view task, const char* name) {
  const int id = mj_name2id(&m, type, name);
  if (id < 0) {
    throw std::runtime_error("task '" + std::string(task) + "' needs " + mju_type2Str(type) +
                             " '" + name + "' in its model, which has none");
  }
  return id;
}

void AppendDofLabels(const mjModel& m, const char* prefix, int first_dof,
                     std::vector<std::string>& out) {
  for (int v = first_dof; v < m.nv; ++v) {
    const char* n = mj_id2name(&m, mjOBJ_JOINT, m.dof_jntid[v]);
    out.push_back(std::string(prefix) + "[" + (n ? n : std::to_string(v)) + "]");
  }
}

void RequireJointAt(const mjModel& m, std::string_view task, const char* name, int qposadr) {
  const int id = RequireId(m, mjOBJ_JOINT, task, name);
  if (m.jnt_qposadr[id] != qposadr || m.jnt_dofadr[id] != qposadr) {
    throw std::runtime_error("task '" + std::string(task) + "' needs joint '" + name +
                             "' at qpos[" + std::to_string(qposadr) + "], found it at qpos[" +
                             std::to_string(m.jnt_qposadr[id]) + "]");
  }
}

void RequireJoints(const mjModel& m, std::string_view task, std::initializer_list<const char*> names) {
  for (const char* n : names) RequireId(m, mjOBJ_JOINT, task, n);
}

void RequireActuators(const mjModel& m, std::string_view task, int nu) {
  if (m.nu != nu) {
    throw std::runtime_error("task '" + std::string(task) + "' needs " + std::to_string(nu) +
                             " actuators in its model, which has " + std::to_string(m.nu));
  }
}

}  // namespace obspace
