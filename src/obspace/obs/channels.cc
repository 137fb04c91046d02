// The channel table and the compute function of every row.
//
// Conventions (see docs/observations.md):
// - every global position has the root's x subtracted (the paper's rule);
// - "root frame" quantities use the site "imu" when the model has one, else the
//   root body frame;
// - velocities/accelerations come from mj_objectVelocity / mj_objectAcceleration
//   (what MuJoCo's gyro / velocimeter / accelerometer sensors compute), so the
//   accelerometer reads +g up at rest and 0 in free fall.
#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <optional>
#include <string>

#include "obspace/obs/channel.h"
#include "obspace/obs/space.h"
#include "obspace/sim/default_observation.h"
#include "obspace/util/numbers.h"

namespace obspace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kXyz[3] = {"x", "y", "z"};
constexpr const char* kRpy[3] = {"roll", "pitch", "yaw"};
constexpr const char* kMat[9] = {"xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"};

std::string ObjName(const mjModel& m, mjtObj type, int id) {
  const char* n = mj_id2name(&m, type, id);
  return (n && n[0]) ? std::string(n) : std::string(mju_type2Str(type)) + std::to_string(id);
}

// Root frame object for IMU-like channels.
mjtObj RootObjType(const ObsModelInfo& info) { return info.imu_site >= 0 ? mjOBJ_SITE : mjOBJ_XBODY; }
int RootObjId(const ObsModelInfo& info) { return info.imu_site >= 0 ? info.imu_site : info.root_body; }

double RootX(const ChannelInput& in) { return in.d.xpos[3 * in.info.root_body]; }

// ---- dimensions ------------------------------------------------------------
int DimJoints(const mjModel&, const ObsModelInfo& i, const ChannelOptions&) { return static_cast<int>(i.joints.size()); }
int DimQ(const mjModel&, const ObsModelInfo& i, const ChannelOptions&) { return static_cast<int>(i.q_index.size()); }
int DimNv(const mjModel& m, const ObsModelInfo&, const ChannelOptions&) { return m.nv; }
int DimNu(const mjModel& m, const ObsModelInfo&, const ChannelOptions&) { return m.nu; }
int Dim1(const mjModel&, const ObsModelInfo&, const ChannelOptions&) { return 1; }
int Dim2(const mjModel&, const ObsModelInfo&, const ChannelOptions&) { return 2; }
int Dim3(const mjModel&, const ObsModelInfo&, const ChannelOptions&) { return 3; }
int DimBodies3(const mjModel&, const ObsModelInfo& i, const ChannelOptions&) { return 3 * static_cast<int>(i.bodies.size()); }
int DimBodies9(const mjModel&, const ObsModelInfo& i, const ChannelOptions&) { return 9 * static_cast<int>(i.bodies.size()); }
int DimTouch(const mjModel&, const ObsModelInfo& i, const ChannelOptions&) { return static_cast<int>(i.touch.size()); }
int DimNoise(const mjModel&, const ObsModelInfo&, const ChannelOptions& o) { return o.dim > 0 ? o.dim : 1; }
int DimSensor(const mjModel& m, const ObsModelInfo&, const ChannelOptions& o) {
  return o.object >= 0 ? m.sensor_dim[o.object] : 0;
}
int DimOai(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&) {
  return i.task ? i.task->DefaultObservationDim(m) : 0;
}

// ---- labels ----------------------------------------------------------------
using Labels = std::vector<std::string>;

void LabelJoints(const char* ch, const mjModel& m, const std::vector<int>& joints, Labels& out) {
  for (int j : joints) out.push_back(std::string(ch) + "[" + ObjName(m, mjOBJ_JOINT, j) + "]");
}
void LabQJt(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) { LabelJoints("q_jt", m, i.joints, out); }
void LabQJtDot(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) { LabelJoints("q_jt_dot", m, i.joints, out); }
void LabQ(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) {
  for (int a : i.q_index) {
    for (int j = 0; j < m.njnt; ++j) {
      const int nq = m.jnt_type[j] == mjJNT_FREE ? 7 : (m.jnt_type[j] == mjJNT_BALL ? 4 : 1);
      if (a >= m.jnt_qposadr[j] && a < m.jnt_qposadr[j] + nq) {
        std::string n = "q[" + ObjName(m, mjOBJ_JOINT, j);
        if (nq > 1) n.append(".").append(std::to_string(a - m.jnt_qposadr[j]));
        out.push_back(n + "]");
      }
    }
  }
}
void LabQDot(const mjModel& m, const ObsModelInfo&, const ChannelOptions&, Labels& out) {
  for (int v = 0; v < m.nv; ++v) {
    const int j = m.dof_jntid[v];
    std::string n = "q_dot[" + ObjName(m, mjOBJ_JOINT, j);
    if (m.jnt_type[j] == mjJNT_FREE || m.jnt_type[j] == mjJNT_BALL) n.append(".").append(std::to_string(v - m.jnt_dofadr[j]));
    out.push_back(n + "]");
  }
}
void LabVec(const char* ch, const char* const* comp, int n, Labels& out) {
  for (int k = 0; k < n; ++k) out.push_back(std::string(ch) + "." + comp[k]);
}
void LabTheta(const mjModel&, const ObsModelInfo&, const ChannelOptions&, Labels& out) { LabVec("theta", kRpy, 3, out); }
void LabThetaDot(const mjModel&, const ObsModelInfo&, const ChannelOptions&, Labels& out) { LabVec("theta_dot", kXyz, 3, out); }
void LabC1Ddot(const mjModel&, const ObsModelInfo&, const ChannelOptions&, Labels& out) { LabVec("C_1_ddot", kXyz, 3, out); }
void LabC1(const mjModel&, const ObsModelInfo&, const ChannelOptions&, Labels& out) { out = {"C_1.y", "C_1.z"}; }
void LabZ(const mjModel&, const ObsModelInfo&, const ChannelOptions&, Labels& out) { out = {"z"}; }
void LabX(const mjModel&, const ObsModelInfo&, const ChannelOptions&, Labels& out) { out = {"x"}; }
void LabC1Dot(const mjModel&, const ObsModelInfo&, const ChannelOptions&, Labels& out) { LabVec("C_1_dot", kXyz, 3, out); }
void LabBodies(const char* ch, const char* const* comp, int n, const mjModel& m, const ObsModelInfo& i, Labels& out) {
  for (int b : i.bodies)
    for (int k = 0; k < n; ++k) out.push_back(std::string(ch) + "[" + ObjName(m, mjOBJ_BODY, b) + "]." + comp[k]);
}
void LabCi(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) { LabBodies("C_i", kXyz, 3, m, i, out); }
void LabCiDot(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) { LabBodies("C_i_dot", kXyz, 3, m, i, out); }
void LabWi(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) { LabBodies("w_i", kXyz, 3, m, i, out); }
void LabRi(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) { LabBodies("r_i", kRpy, 3, m, i, out); }
void LabRmat(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) { LabBodies("R_i", kMat, 9, m, i, out); }
void LabTouch(const char* ch, const mjModel& m, const ObsModelInfo& i, Labels& out) {
  for (int s : i.touch) out.push_back(std::string(ch) + "[" + ObjName(m, mjOBJ_SITE, m.sensor_objid[s]) + "]");
}
void LabContact(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) { LabTouch("c_i", m, i, out); }
void LabContactCount(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) { LabTouch("sum_c_i", m, i, out); }
void LabPrevAction(const mjModel& m, const ObsModelInfo&, const ChannelOptions&, Labels& out) {
  for (int a = 0; a < m.nu; ++a) out.push_back("a_prev[" + ObjName(m, mjOBJ_ACTUATOR, a) + "]");
}
void LabT(const mjModel&, const ObsModelInfo&, const ChannelOptions&, Labels& out) { out = {"t"}; }
void LabFrame(const mjModel&, const ObsModelInfo&, const ChannelOptions&, Labels& out) { out = {"frame"}; }
void LabNoise(const mjModel& m, const ObsModelInfo& i, const ChannelOptions& o, Labels& out) {
  const int n = DimNoise(m, i, o);
  for (int k = 0; k < n; ++k) out.push_back("noise[" + std::to_string(k) + "]");
}
void LabOai(const mjModel& m, const ObsModelInfo& i, const ChannelOptions&, Labels& out) {
  if (i.task) out = i.task->DefaultObservationLabels(m);
}
void LabSensor(const mjModel& m, const ObsModelInfo&, const ChannelOptions& o, Labels& out) {
  // sensor:<name>, with x, y, z (3 numbers) or w, x, y, z (a quaternion) or [k].
  const int s = o.object;
  const std::string base = std::string(kSensorPrefix) + ObjName(m, mjOBJ_SENSOR, s);
  const int n = m.sensor_dim[s];
  static const char* const kWxyz[4] = {"w", "x", "y", "z"};
  for (int k = 0; k < n; ++k) {
    if (n == 1) {
      out.push_back(base);
    } else if (n == 3) {
      out.push_back(base + "." + kXyz[k]);
    } else if (n == 4 && m.sensor_type[s] == mjSENS_FRAMEQUAT) {
      out.push_back(base + "." + kWxyz[k]);
    } else {
      out.push_back(base + "[" + std::to_string(k) + "]");
    }
  }
}

// ---- compute ---------------------------------------------------------------
void F(double v, float* out) { *out = static_cast<float>(v); }

void CompQJt(const ChannelInput& in, float* out) {
  for (int j : in.info.joints) F(in.d.qpos[in.m.jnt_qposadr[j]], out++);
}
void CompQJtDot(const ChannelInput& in, float* out) {
  for (int j : in.info.joints) F(in.d.qvel[in.m.jnt_dofadr[j]], out++);
}
void CompQ(const ChannelInput& in, float* out) {
  for (int a : in.info.q_index) F(in.d.qpos[a], out++);
}
void CompQDot(const ChannelInput& in, float* out) {
  for (int v = 0; v < in.m.nv; ++v) F(in.d.qvel[v], out++);
}
const mjtNum* RootMat(const ChannelInput& in) {
  return in.info.imu_site >= 0 ? in.d.site_xmat + 9 * in.info.imu_site : in.d.xmat + 9 * in.info.root_body;
}
void CompTheta(const ChannelInput& in, float* out) {
  double rpy[3];
  MatToEuler(RootMat(in), rpy);
  for (double v : rpy) F(v, out++);
}
void CompThetaDot(const ChannelInput& in, float* out) {
  mjtNum v[6];  // [angular; linear] in the root frame: a gyro
  mj_objectVelocity(&in.m, &in.d, RootObjType(in.info), RootObjId(in.info), v, 1);
  for (int k = 0; k < 3; ++k) F(v[k], out++);
}
void CompC1Ddot(const ChannelInput& in, float* out) {
  mjtNum a[6];  // [angular; linear] in the root frame: an accelerometer (+g up at rest)
  mj_objectAcceleration(&in.m, &in.d, RootObjType(in.info), RootObjId(in.info), a, 1);
  for (int k = 3; k < 6; ++k) F(a[k], out++);
}
void CompC1(const ChannelInput& in, float* out) {
  const mjtNum* p = in.d.xpos + 3 * in.info.root_body;
  F(p[1], out);
  F(p[2], out + 1);
}
void CompZ(const ChannelInput& in, float* out) { F(in.d.xpos[3 * in.info.root_body + 2], out); }
void CompX(const ChannelInput& in, float* out) { F(RootX(in), out); }
void CompC1Dot(const ChannelInput& in, float* out) {
  mjtNum v[6];  // world-frame velocity of the root body frame
  mj_objectVelocity(&in.m, &in.d, mjOBJ_XBODY, in.info.root_body, v, 0);
  for (int k = 3; k < 6; ++k) F(v[k], out++);
}
void CompCi(const ChannelInput& in, float* out) {
  const double x0 = RootX(in);
  for (int b : in.info.bodies) {
    const mjtNum* p = in.d.xipos + 3 * b;
    F(p[0] - x0, out++);
    F(p[1], out++);
    F(p[2], out++);
  }
}
void BodyComVel(const ChannelInput& in, int first, float* out) {
  mjtNum v[6];  // [angular; linear] at the body COM, world orientation
  for (int b : in.info.bodies) {
    mj_objectVelocity(&in.m, &in.d, mjOBJ_BODY, b, v, 0);
    for (int k = first; k < first + 3; ++k) F(v[k], out++);
  }
}
void CompCiDot(const ChannelInput& in, float* out) { BodyComVel(in, 3, out); }
void CompWi(const ChannelInput& in, float* out) { BodyComVel(in, 0, out); }
void CompRi(const ChannelInput& in, float* out) {
  double rpy[3];
  for (int b : in.info.bodies) {
    MatToEuler(in.d.xmat + 9 * b, rpy);
    for (double v : rpy) F(v, out++);
  }
}
void CompRmat(const ChannelInput& in, float* out) {
  for (int b : in.info.bodies)
    for (int k = 0; k < 9; ++k) F(in.d.xmat[9 * b + k], out++);
}
void CompContact(const ChannelInput& in, float* out) {
  for (int s : in.info.touch) *out++ = in.d.sensordata[in.m.sensor_adr[s]] > in.opt.contact_threshold ? 1.0f : 0.0f;
}
void CompContactCount(const ChannelInput& in, float* out) {
  for (float c : in.rt.contact_count) *out++ = c;
}
void CompPrevAction(const ChannelInput& in, float* out) {
  for (float a : in.rt.prev_action) *out++ = a;
}
void CompT(const ChannelInput& in, float* out) { F(in.d.time, out); }
void CompFrame(const ChannelInput& in, float* out) { F(static_cast<double>(in.rt.frame), out); }
void CompNoise(const ChannelInput& in, float* out) {
  const int n = DimNoise(in.m, in.info, in.opt);
  for (int k = 0; k < n; ++k) F(in.rt.noise_rng.Uniform(-1.0, 1.0), out++);
}
void CompOai(const ChannelInput& in, float* out) { in.info.task->DefaultObservation(in.m, in.d, out); }
void CompSensor(const ChannelInput& in, float* out) {
  const int s = in.opt.object;
  const mjtNum* v = in.d.sensordata + in.m.sensor_adr[s];
  for (int k = 0; k < in.m.sensor_dim[s]; ++k) F(v[k], out++);
}

using G = ChannelGroup;
using S = ChannelStage;

// The channel table. hardware = measurable on a real robot without state estimation.
const ChannelDef kChannels[] = {
    {"q_jt", "q_jt", "joint positions (encoders): every actuated joint and every joint below the root; the unactuated root joints of a floating base excluded", G::kJoint, S::kState, true, -M_PI, M_PI, "joint", DimJoints, LabQJt, CompQJt},
    {"q_jt_dot", "q_jt dot", "joint velocities", G::kJoint, S::kState, true, -10, 10, "joint/s", DimJoints, LabQJtDot, CompQJtDot},
    {"q", "q", "generalized coordinates [q_root, q_jt], a floating root's x removed", G::kJoint, S::kState, false, -kInf, kInf, "qpos", DimQ, LabQ, CompQ},
    {"q_dot", "q dot", "generalized velocities (all of qvel)", G::kJoint, S::kState, false, -10, 10, "qvel", DimNv, LabQDot, CompQDot},
    {"theta", "theta", "root orientation as roll, pitch, yaw (R = Rz Ry Rx)", G::kImu, S::kPosition, true, -M_PI, M_PI, "rad", Dim3, LabTheta, CompTheta},
    {"theta_dot", "theta dot", "root angular velocity in the root frame (a gyro)", G::kImu, S::kVelocity, true, -10, 10, "rad/s", Dim3, LabThetaDot, CompThetaDot},
    {"c1_ddot", "C_1 ddot", "root linear acceleration in the root frame (an accelerometer: +g up at rest, 0 in free fall)", G::kImu, S::kAcceleration, true, -100, 100, "m/s^2", Dim3, LabC1Ddot, CompC1Ddot},
    {"c1", "C_1", "root position y, z (x is subtracted, so identically 0, and dropped)", G::kRootPosition, S::kPosition, false, -kInf, kInf, "m", Dim2, LabC1, CompC1, "C_1"},
    {"z", "z", "root height", G::kRootPosition, S::kPosition, false, 0, kInf, "m", Dim1, LabZ, CompZ},
    {"c1_dot", "C_1 dot", "root linear velocity, world frame", G::kRootVelocity, S::kVelocity, false, -10, 10, "m/s", Dim3, LabC1Dot, CompC1Dot, "C_1_dot"},
    {"c_i", "C_1..N", "every body's COM (xipos), root x subtracted", G::kCartesian, S::kPosition, false, -kInf, kInf, "m", DimBodies3, LabCi, CompCi, "cartesian"},
    {"c_i_dot", "C_1..N dot", "every body's COM linear velocity, world frame", G::kCartesian, S::kVelocity, false, -10, 10, "m/s", DimBodies3, LabCiDot, CompCiDot},
    {"w_i", "omega_1..N", "every body's angular velocity, world frame", G::kCartesian, S::kVelocity, false, -10, 10, "rad/s", DimBodies3, LabWi, CompWi},
    {"r_i", "r_1..N", "every body's orientation as roll, pitch, yaw", G::kCartesian, S::kPosition, false, -M_PI, M_PI, "rad", DimBodies3, LabRi, CompRi},
    {"rmat_i", "R_1..N", "every body's rotation matrix (row-major)", G::kCartesian, S::kPosition, false, -1, 1, "1", DimBodies9, LabRmat, CompRmat},
    {"contact", "c_i", "binary flags: touch sensor at a contact site > threshold (default 0 N)", G::kContact, S::kState, true, 0, 1, "1 (flag)", DimTouch, LabContact, CompContact, "contact"},
    {"contact_count", "sum c_i", "cumulative contact flags this episode", G::kProbe, S::kState, true, 0, kInf, "count", DimTouch, LabContactCount, CompContactCount},
    {"prev_action", "a_{t-1}", "the previous action (0 at episode start)", G::kPreviousAction, S::kState, true, -1, 1, "actuator", DimNu, LabPrevAction, CompPrevAction, "prev_action"},
    {"x", "x", "root x (grows without bound: \"malicious\")", G::kProbe, S::kPosition, false, -kInf, kInf, "m", Dim1, LabX, CompX},
    {"t", "t", "simulation time since reset", G::kProbe, S::kState, true, 0, kInf, "s", Dim1, LabT, CompT},
    {"frame", "frame", "env steps since reset", G::kProbe, S::kState, true, 0, kInf, "steps", Dim1, LabFrame, CompFrame},
    {"noise", "noise", "U(-1, 1) noise, option `dim` (default 1)", G::kProbe, S::kState, true, -1, 1, "1", DimNoise, LabNoise, CompNoise},
    {"sensor", "s", "a <sensor> of the model, named sensor:<name>: its sensordata at the current state (dimension and noise attribute from the MJCF)", G::kSensor, S::kForward, true, -kInf, kInf, "sensor", DimSensor, LabSensor, CompSensor, nullptr},
    {"oai", "OAI", "Gym's default observation, element for element", G::kDefault, S::kState, false, -kInf, kInf, "oai", DimOai, LabOai, CompOai},
};

}  // namespace

const char* GroupName(ChannelGroup g) {
  switch (g) {
    case G::kJoint: return "joint";
    case G::kImu: return "imu";
    case G::kRootPosition: return "root_position";
    case G::kRootVelocity: return "root_velocity";
    case G::kCartesian: return "cartesian";
    case G::kContact: return "contact";
    case G::kPreviousAction: return "previous_action";
    case G::kSensor: return "sensor";
    case G::kProbe: return "probe";
    case G::kDefault: return "default";
  }
  return "?";
}

const char* StageName(ChannelStage s) {
  switch (s) {
    case S::kState: return "state";
    case S::kPosition: return "position";
    case S::kVelocity: return "velocity";
    case S::kAcceleration: return "acceleration";
    case S::kForward: return "forward";
  }
  return "?";
}

std::span<const ChannelDef> Channels() { return kChannels; }

const ChannelDef* FindChannel(std::string_view name) {
  if (name == "sensor") return nullptr;  // the row is named by its sensors only
  if (name.starts_with(kSensorPrefix)) name = name.size() > kSensorPrefix.size() ? "sensor" : "";
  for (const ChannelDef& c : kChannels)
    if (name == c.name) return &c;
  return nullptr;
}

int ResolveChannelObject(const mjModel& m, std::string_view name) {
  if (!name.starts_with(kSensorPrefix)) return -1;
  const std::string sensor(name.substr(kSensorPrefix.size()));
  const int id = mj_name2id(&m, mjOBJ_SENSOR, sensor.c_str());
  if (id < 0) {
    std::string names;
    for (int s = 0; s < m.nsensor; ++s) {
      const char* n = mj_id2name(&m, mjOBJ_SENSOR, s);
      if (n && n[0]) names += (names.empty() ? "" : ", ") + std::string(kSensorPrefix) + n;
    }
    throw std::invalid_argument("no sensor '" + sensor + "' in this model; its sensor channels: " +
                                (names.empty() ? "(none: the model has no named <sensor>)" : names));
  }
  return id;
}

std::vector<std::string> ChannelNamesOn(const mjModel& m, const ObsModelInfo& info) {
  std::vector<std::string> out;
  const ChannelOptions opt;
  for (const ChannelDef& c : kChannels) {
    if (c.group == G::kSensor) {
      for (int s = 0; s < m.nsensor; ++s) {
        const char* n = mj_id2name(&m, mjOBJ_SENSOR, s);
        if (n && n[0]) out.push_back(std::string(kSensorPrefix) + n);
      }
    } else if (c.dim(m, info, opt) > 0) {
      out.push_back(c.name);
    }
  }
  return out;
}

std::string ChannelNameList(const mjModel& m, const ObsModelInfo& info) {
  std::string out;
  for (const std::string& n : ChannelNamesOn(m, info)) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void MatToEuler(const mjtNum* R, double* rpy) {
  // R = Rz(yaw) Ry(pitch) Rx(roll), row-major.
  const double sp = -R[6];
  rpy[1] = std::asin(sp < -1 ? -1 : (sp > 1 ? 1 : sp));
  if (std::abs(sp) < 1.0 - 1e-12) {
    rpy[0] = std::atan2(R[7], R[8]);
    rpy[2] = std::atan2(R[3], R[0]);
  } else {  // gimbal lock: put all of the rotation in yaw
    rpy[0] = 0.0;
    rpy[2] = std::atan2(-R[1], R[4]);
  }
}

ObsModelInfo ObsModelInfo::Resolve(const mjModel& m, const DefaultObservationSource* task) {
  ObsModelInfo info;
  info.task = task;
  // Root: the body of the first joint, walked up to the child of the world.
  if (m.njnt > 0) {
    int b = m.jnt_bodyid[0];
    while (m.body_parentid[b] != 0) b = m.body_parentid[b];
    info.root_body = b;
  } else {
    info.root_body = m.nbody > 1 ? 1 : 0;
  }
  // Joints driven by an actuator have an encoder: an actuated joint of the
  // root body (InvertedDoublePendulum's cart slider) is a q_jt joint like
  // any other, while the unactuated root joints of a floating base (Hopper's
  // rootx/rootz/rooty) are not.
  std::vector<bool> actuated(static_cast<size_t>(m.njnt), false);
  for (int a = 0; a < m.nu; ++a) {
    if (m.actuator_trntype[a] == mjTRN_JOINT && m.actuator_trnid[2 * a] >= 0) {
      actuated[static_cast<size_t>(m.actuator_trnid[2 * a])] = true;
    }
  }
  for (int j = 0; j < m.njnt; ++j) {
    const bool joint_type = m.jnt_type[j] == mjJNT_HINGE || m.jnt_type[j] == mjJNT_SLIDE;
    if (m.jnt_bodyid[j] == info.root_body && actuated[static_cast<size_t>(j)] && joint_type) {
      info.root_joints.push_back(j);
      info.joints.push_back(j);
    } else if (m.jnt_bodyid[j] == info.root_body) {
      info.root_joints.push_back(j);
      if (m.jnt_type[j] == mjJNT_FREE) {
        info.root_x_qpos = m.jnt_qposadr[j];
      } else if (m.jnt_type[j] == mjJNT_SLIDE && std::abs(m.jnt_axis[3 * j]) > 0.999 &&
                 info.root_x_qpos < 0) {
        info.root_x_qpos = m.jnt_qposadr[j];
      }
    } else if (joint_type) {
      info.joints.push_back(j);
    }
  }
  for (int a = 0; a < m.nq; ++a)
    if (a != info.root_x_qpos) info.q_index.push_back(a);
  // C_1..N: the root first, then every other body below the world in tree order.
  info.bodies.push_back(info.root_body);
  for (int b = 1; b < m.nbody; ++b)
    if (b != info.root_body) info.bodies.push_back(b);
  info.imu_site = mj_name2id(&m, mjOBJ_SITE, "imu");
  for (int s = 0; s < m.nsensor; ++s)
    if (m.sensor_type[s] == mjSENS_TOUCH) info.touch.push_back(s);
  return info;
}

namespace {

// Units of qpos[a]: rad for a hinge, m for a slide, m or 1 for a free or
// ball joint's position and quaternion.
std::string QposUnits(const mjModel& m, int a) {
  for (int j = 0; j < m.njnt; ++j) {
    const int k = a - m.jnt_qposadr[j];
    switch (m.jnt_type[j]) {
      case mjJNT_FREE:
        if (k >= 0 && k < 7) return k < 3 ? "m" : "1";
        break;
      case mjJNT_BALL:
        if (k >= 0 && k < 4) return "1";
        break;
      case mjJNT_SLIDE:
        if (k == 0) return "m";
        break;
      default:
        if (k == 0) return "rad";
    }
  }
  return "1";
}

// Units of qvel[v]: rad/s for a rotational degree of freedom, m/s for a translational one.
std::string QvelUnits(const mjModel& m, int v) {
  const int j = m.dof_jntid[v];
  if (m.jnt_type[j] == mjJNT_SLIDE) return "m/s";
  if (m.jnt_type[j] == mjJNT_FREE && v - m.jnt_dofadr[j] < 3) return "m/s";
  return "rad/s";
}

std::string JointUnits(const mjModel& m, int j, bool rate) {
  const bool slide = m.jnt_type[j] == mjJNT_SLIDE;
  return std::string(slide ? "m" : "rad") + (rate ? "/s" : "");
}

// Units of actuator a's ctrl: a position servo's target is in its joint's
// units, a velocity servo's in the joint's rate; a motor's ctrl is scaled
// by its gear into force (N) or torque (N m).
std::string ActuatorUnits(const mjModel& m, int a) {
  const int j = m.actuator_trntype[a] == mjTRN_JOINT ? m.actuator_trnid[2 * a] : -1;
  const mjtNum* bias = m.actuator_biasprm + a * mjNBIAS;
  if (j >= 0 && bias[1] != 0) return JointUnits(m, j, false) + " (position target)";
  if (j >= 0 && bias[2] != 0) return JointUnits(m, j, true) + " (velocity target)";
  const std::string force = j >= 0 && m.jnt_type[j] == mjJNT_SLIDE ? "N" : (j >= 0 ? "N m" : "N or N m");
  return fmt::format("ctrl ({} = {:g} x ctrl)", force, m.actuator_gear[6 * a]);
}

}  // namespace

std::string SensorUnits(const mjModel& m, int s) {
  switch (m.sensor_type[s]) {
    case mjSENS_TOUCH: case mjSENS_FORCE: return "N";
    case mjSENS_TORQUE: return "N m";
    case mjSENS_ACCELEROMETER: case mjSENS_FRAMELINACC: return "m/s^2";
    case mjSENS_FRAMEANGACC: return "rad/s^2";
    case mjSENS_VELOCIMETER: case mjSENS_FRAMELINVEL: case mjSENS_SUBTREELINVEL: return "m/s";
    case mjSENS_GYRO: case mjSENS_FRAMEANGVEL: case mjSENS_BALLANGVEL: return "rad/s";
    case mjSENS_MAGNETOMETER: return "T (the model's magnetic field units)";
    case mjSENS_RANGEFINDER: case mjSENS_FRAMEPOS: case mjSENS_SUBTREECOM: case mjSENS_TENDONPOS: return "m";
    case mjSENS_TENDONVEL: return "m/s";
    case mjSENS_FRAMEQUAT: case mjSENS_BALLQUAT: case mjSENS_FRAMEXAXIS: case mjSENS_FRAMEYAXIS:
    case mjSENS_FRAMEZAXIS: return "1";
    case mjSENS_SUBTREEANGMOM: return "kg m^2/s";
    case mjSENS_JOINTPOS: case mjSENS_JOINTLIMITPOS: return JointUnits(m, m.sensor_objid[s], false);
    case mjSENS_JOINTVEL: case mjSENS_JOINTLIMITVEL: return JointUnits(m, m.sensor_objid[s], true);
    case mjSENS_JOINTLIMITFRC: case mjSENS_TENDONLIMITFRC: return "N or N m";
    case mjSENS_TENDONLIMITPOS: return "m";
    case mjSENS_TENDONLIMITVEL: return "m/s";
    case mjSENS_ACTUATORPOS: return "actuator length (m or rad)";
    case mjSENS_ACTUATORVEL: return "actuator velocity (m/s or rad/s)";
    case mjSENS_ACTUATORFRC: return "N or N m";
    case mjSENS_CLOCK: return "s";
    default: return "user";
  }
}

const char* SensorTypeName(int type) {
  static const char* const kNames[] = {
      "touch",          "accelerometer",  "velocimeter",    "gyro",           "force",         "torque",
      "magnetometer",   "rangefinder",    "jointpos",       "jointvel",       "tendonpos",     "tendonvel",
      "actuatorpos",    "actuatorvel",    "actuatorfrc",    "ballquat",       "ballangvel",    "jointlimitpos",
      "jointlimitvel",  "jointlimitfrc",  "tendonlimitpos", "tendonlimitvel", "tendonlimitfrc", "framepos",
      "framequat",      "framexaxis",     "frameyaxis",     "framezaxis",     "framelinvel",   "frameangvel",
      "framelinacc",    "frameangacc",    "subtreecom",     "subtreelinvel",  "subtreeangmom", "clock",
      "user"};
  static_assert(sizeof(kNames) / sizeof(kNames[0]) == mjSENS_USER + 1, "one name per mjtSensor");
  return type >= 0 && type <= mjSENS_USER ? kNames[type] : "sensor";
}

std::string UnitsText(const ChannelDef& def) {
  const std::string u = def.units;
  if (u == "joint") return "rad or m, by joint type";
  if (u == "joint/s") return "rad/s or m/s, by joint type";
  if (u == "qpos") return "rad or m (1 for a quaternion), by coordinate";
  if (u == "qvel") return "rad/s or m/s, by degree of freedom";
  if (u == "sensor") return "the sensor type's (m/s^2, rad/s, N, ...)";
  if (u == "actuator") return "each actuator's ctrl";
  if (u == "oai") return "as Gymnasium's default observation";
  return u;
}

std::string ShortUnits(const std::vector<std::string>& units) {
  std::vector<std::string> seen;
  for (const std::string& u : units)
    if (std::find(seen.begin(), seen.end(), u) == seen.end()) seen.push_back(u);
  std::string out;
  for (const std::string& u : seen) out += (out.empty() ? "" : ",") + u;
  return out.empty() ? "-" : out;
}

std::vector<std::string> DimensionUnits(const mjModel& m, const ObsModelInfo& info, const ChannelSlice& sl) {
  std::vector<std::string> out;
  const std::string u = sl.def ? sl.def->units : "actuator";
  if (u == "joint" || u == "joint/s") {
    for (int j : info.joints) out.push_back(JointUnits(m, j, u == "joint/s"));
  } else if (u == "qpos") {
    for (int a : info.q_index) out.push_back(QposUnits(m, a));
  } else if (u == "qvel") {
    for (int v = 0; v < m.nv; ++v) out.push_back(QvelUnits(m, v));
  } else if (u == "actuator") {
    for (int a = 0; a < m.nu; ++a) out.push_back(ActuatorUnits(m, a));
  } else if (u == "sensor") {
    out.assign(static_cast<size_t>(sl.size), SensorUnits(m, sl.options.object));
  } else if (u == "oai") {
    out.assign(static_cast<size_t>(sl.size), "as Gymnasium's default observation (see the label)");
  } else {
    out.assign(static_cast<size_t>(sl.size), u);
  }
  out.resize(static_cast<size_t>(sl.size), u);
  return out;
}

std::span<const CorruptionField> CorruptionFields() {
  static const CorruptionField kFields[] = {
      {"noise", "std of additive Gaussian noise, drawn every step", ">= 0", &Corruption::noise, nullptr,
       [](double v) { return v >= 0; }},
      {"noise_uniform", "half-width of additive uniform noise, every step", ">= 0", &Corruption::noise_uniform,
       nullptr, [](double v) { return v >= 0; }},
      {"bias", "std of a Gaussian bias drawn at reset, constant in the episode", ">= 0", &Corruption::bias, nullptr,
       [](double v) { return v >= 0; }},
      {"quant", "resolution: round to a multiple of quant (an encoder's step)", ">= 0", &Corruption::quant, nullptr,
       [](double v) { return v >= 0; }},
      {"delay", "control steps between measurement and delivery", "an integer in [0, 64]", nullptr,
       &Corruption::delay, [](double v) { return v >= 0 && v <= 64 && v == std::floor(v); }},
      {"dropout", "per-step probability that the last delivered value is held", "in [0, 1)", &Corruption::dropout,
       nullptr, [](double v) { return v >= 0 && v < 1; }},
      {"clip", "> 0: clip to [-clip, clip]", ">= 0", &Corruption::clip, nullptr, [](double v) { return v >= 0; }},
      {"scale", "multiply last", "a non-zero number", &Corruption::scale, nullptr, [](double v) { return v != 0; }},
  };
  return kFields;
}

std::span<const ChannelOptionField> ChannelOptionFields() {
  static const ChannelOptionField kFields[] = {
      {"dim", "size of a sized channel (noise); 0: the channel's default", "an integer >= 1", nullptr,
       &ChannelOptions::dim, [](double v) { return v >= 1; }},
      {"contact_threshold", "touch force (N) above which a contact flag is on", "a number",
       &ChannelOptions::contact_threshold, nullptr, [](double v) { return std::isfinite(v); }},
  };
  return kFields;
}

bool ChannelOptions::Plain() const {
  for (const ChannelOptionField& f : ChannelOptionFields())
    if (f.Get(*this) != 0.0) return false;
  return !corruption.Active();
}

std::string CorruptionKeys() {
  std::string out;
  for (const CorruptionField& f : CorruptionFields()) out += (out.empty() ? "" : ", ") + std::string(f.key);
  return out;
}

Corruption Corruption::Overlay(const Corruption& more) const {
  const Corruption none;
  Corruption out = *this;
  for (const CorruptionField& f : CorruptionFields())
    if (f.Get(more) != f.Get(none)) f.Set(out, f.Get(more));
  return out;
}

bool SetCorruptionField(Corruption& c, const std::string& key, const std::string& value) {
  for (const CorruptionField& f : CorruptionFields()) {
    if (key != f.key) continue;
    if (!StartsWithNumber(value)) throw std::invalid_argument("bad value '" + value + "' for option '" + key + "' (a number)");
    const std::optional<double> v = f.Read(value);
    if (!v) {
      // A real member's text that is no finite number at all says so; else the field's own range.
      const bool number = f.integer || ReadNumber(value).has_value();
      throw std::invalid_argument(key + "=" + value + " is invalid: must be " + (number ? f.valid : "a finite number"));
    }
    f.Set(c, *v);
    return true;
  }
  return false;
}

std::string CorruptionText(const Corruption& c) {
  const Corruption none;
  std::string out;
  // {} prints the shortest text that reads back to the same double.
  for (const CorruptionField& f : CorruptionFields())
    if (f.Get(c) != f.Get(none)) out += (out.empty() ? "" : ";") + fmt::format("{}={}", f.key, f.Get(c));
  return out;
}

Corruption ParseCorruptionText(const std::string& text) {
  Corruption c;
  for (const std::string& item : SplitList(text, ';', /*trim=*/false)) {
    const size_t eq = item.find('=');
    try {
      if (eq == std::string::npos || eq == 0) {
        throw std::invalid_argument("'" + item + "' is not key=value; keys: " + CorruptionKeys());
      }
      if (!SetCorruptionField(c, item.substr(0, eq), item.substr(eq + 1))) {
        throw std::invalid_argument("unknown option '" + item.substr(0, eq) + "'; valid options: " + CorruptionKeys());
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("corruption '" + text + "': " + e.what());
    }
  }
  return c;
}

}  // namespace obspace
