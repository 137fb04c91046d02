// Observation channels on small inline scenes whose answers follow from
// geometry and physics: poses, Euler angles, IMU readings (compared with
// MuJoCo's own sensors), contact flags and counts, and the history layout.
#include "obspace/obs/channel.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/env/env.h"
#include "obspace/sim/model.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/rng.h"

namespace obspace {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

// ---- rotation helpers (row-major 3x3), written independently of the library ----
using Mat3 = std::array<double, 9>;
using Vec3 = std::array<double, 3>;

Mat3 Rx(double a) { return {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)}; }
Mat3 Ry(double a) { return {std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)}; }
Mat3 Rz(double a) { return {std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1}; }

Mat3 Mul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return c;
}
Vec3 Apply(const Mat3& a, const Vec3& v) {
  Vec3 r{};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r[i] += a[3 * i + k] * v[k];
  return r;
}
Mat3 Transpose(const Mat3& a) { return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]}; }
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Quaternions (w, x, y, z): Hamilton product, so QuatZ(a)*QuatY(b)*QuatX(c) is Rz*Ry*Rx.
using Quat = std::array<double, 4>;
Quat QMul(const Quat& p, const Quat& q) {
  return {p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
          p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
          p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
          p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0]};
}
Quat QuatX(double a) { return {std::cos(a / 2), std::sin(a / 2), 0, 0}; }
Quat QuatY(double a) { return {std::cos(a / 2), 0, std::sin(a / 2), 0}; }
Quat QuatZ(double a) { return {std::cos(a / 2), 0, 0, std::sin(a / 2)}; }

std::string QuatAttr(const Quat& q) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%.17g %.17g %.17g %.17g", q[0], q[1], q[2], q[3]);
  return buf;
}

// Replaces every "{KEY}" in `xml` by `value`.
std::string Subst(std::string xml, const std::string& key, const std::string& value) {
  const std::string k = "{" + key + "}";
  for (size_t at = xml.find(k); at != std::string::npos; at = xml.find(k)) xml.replace(at, k.size(), value);
  return xml;
}

// A bare model, its data and one observation space over it.
struct Scene {
  Scene(const std::string& xml, std::string_view spec_text)
      : model(LoadModelFromString(xml)),
        data(MakeData(model.get())),
        space(ObservationSpace::Build(*model, nullptr, ParseSpaceSpec(spec_text))) {
    space->InitRuntime(rt);
    obs.assign(space->dim(), 0.0f);
  }
  const mjModel& m() const { return *model; }
  mjData& d() { return *data; }
  void Forward() { mj_forward(model.get(), data.get()); }
  void Steps(int n) {
    for (int i = 0; i < n; ++i) mj_step(model.get(), data.get());
  }
  // Refresh + Reset: the first observation of the current state.
  void ResetObs() {
    space->Refresh(*model, *data);
    space->Reset(*model, *data, rt, obs);
  }
  void ObserveObs(const std::vector<float>& action) {
    space->Refresh(*model, *data);
    space->Observe(*model, *data, rt, action, obs);
  }
  // The values of one channel at lag 0.
  std::vector<double> Ch(std::string_view name, int lag = 0) const {
    for (const ChannelSlice* s : space->Find(name))
      if (s->lag == lag) return std::vector<double>(obs.begin() + s->offset, obs.begin() + s->offset + s->size);
    ADD_FAILURE() << "no slice " << name << " lag " << lag;
    return {};
  }
  std::vector<double> Sensor(int id) const {
    const mjtNum* p = data->sensordata + model->sensor_adr[id];
    return std::vector<double>(p, p + model->sensor_dim[id]);
  }

  ModelPtr model;
  DataPtr data;
  std::shared_ptr<const ObservationSpace> space;
  ObsRuntime rt;
  std::vector<float> obs;
};

void ExpectNear(const std::vector<double>& got, const std::vector<double>& want, double tol,
                const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << what << "[" << i << "]";
}
template <size_t N>
std::vector<double> V(const std::array<double, N>& a) {
  return std::vector<double>(a.begin(), a.end());
}

// ---- MatToEuler -------------------------------------------------------------

TEST(MatToEuler, RecoversComposedAngles) {
  // R = Rz(yaw) Ry(pitch) Rx(roll) -> (roll, pitch, yaw), away from gimbal lock.
  const double cases[][3] = {{0.3, -0.7, 1.1}, {-2.5, 1.2, -3.0}, {1.0, 0.0, 0.0},
                             {0.0, kPi / 6, 0.0}, {0.0, 0.0, -kPi / 2}, {3.1, -1.5, 2.9}};
  for (const auto& c : cases) {
    const Mat3 r = Mul(Rz(c[2]), Mul(Ry(c[1]), Rx(c[0])));
    double rpy[3];
    MatToEuler(r.data(), rpy);
    EXPECT_NEAR(rpy[0], c[0], 1e-12);
    EXPECT_NEAR(rpy[1], c[1], 1e-12);
    EXPECT_NEAR(rpy[2], c[2], 1e-12);
  }
  double rpy[3];
  const Mat3 identity = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  MatToEuler(identity.data(), rpy);
  EXPECT_EQ(rpy[0], 0.0);
  EXPECT_EQ(rpy[1], 0.0);
  EXPECT_EQ(rpy[2], 0.0);
}

TEST(MatToEuler, GimbalLockStillReproducesTheRotation) {
  // At pitch +-90 deg only yaw -/+ roll is defined; the angles must rebuild R.
  for (double pitch : {kPi / 2, -kPi / 2}) {
    const Mat3 r = Mul(Rz(0.4), Mul(Ry(pitch), Rx(-0.9)));
    double rpy[3];
    MatToEuler(r.data(), rpy);
    EXPECT_NEAR(rpy[1], pitch, 1e-6);
    const Mat3 back = Mul(Rz(rpy[2]), Mul(Ry(rpy[1]), Rx(rpy[0])));
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(back[k], r[k], 1e-9) << "pitch " << pitch << " k " << k;
  }
}

// ---- poses: c_i, r_i, rmat_i ---------------------------------------------------

TEST(CartesianChannels, PitchOfThirtyDegrees) {
  const std::string xml = Subst(R"(
<mujoco>
  <worldbody>
    <body name="a" pos="0.4 -0.3 1.2" quat="{Q}">
      <geom type="sphere" size="0.1"/>
    </body>
  </worldbody>
</mujoco>)", "Q", QuatAttr(QuatY(kPi / 6)));
  Scene s(xml, "c_i,r_i,rmat_i");
  s.Forward();
  s.ResetObs();
  // A sphere at the body origin: COM = body pos; the root's own x is subtracted.
  ExpectNear(s.Ch("c_i"), {0.0, -0.3, 1.2}, 1e-6, "c_i");
  ExpectNear(s.Ch("r_i"), {0.0, kPi / 6, 0.0}, 1e-6, "r_i");
  ExpectNear(s.Ch("rmat_i"), V(Ry(kPi / 6)), 1e-6, "rmat_i");
}

TEST(CartesianChannels, ComposedRotationOffsetGeomAndChild) {
  const double yaw = 0.8, pitch = -0.5, roll = 1.3;
  const Quat qa = QMul(QuatZ(yaw), QMul(QuatY(pitch), QuatX(roll)));
  const double child_pitch = 0.35;
  std::string xml = R"(
<mujoco>
  <worldbody>
    <body name="a" pos="0.7 -0.2 1.5" quat="{QA}">
      <geom type="sphere" size="0.1" pos="0.3 0.1 -0.2"/>
      <body name="b" pos="0.5 0 0" quat="{QB}">
        <geom type="sphere" size="0.05" pos="0 0 0.2"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";
  xml = Subst(Subst(xml, "QA", QuatAttr(qa)), "QB", QuatAttr(QuatY(child_pitch)));
  Scene s(xml, "c_i,r_i,rmat_i");
  s.Forward();
  s.ResetObs();

  const Vec3 pa = {0.7, -0.2, 1.5};
  const Mat3 ra = Mul(Rz(yaw), Mul(Ry(pitch), Rx(roll)));
  const Mat3 rb = Mul(ra, Ry(child_pitch));
  const Vec3 oa = Apply(ra, {0.3, 0.1, -0.2});  // COM offset of a, in the world
  const Vec3 pb_local = Apply(ra, {0.5, 0, 0});
  const Vec3 ob = Apply(rb, {0, 0, 0.2});
  const double x0 = pa[0];  // the root body's x
  const std::vector<double> want_ci = {pa[0] + oa[0] - x0, pa[1] + oa[1], pa[2] + oa[2],
                                       pa[0] + pb_local[0] + ob[0] - x0, pa[1] + pb_local[1] + ob[1],
                                       pa[2] + pb_local[2] + ob[2]};
  ExpectNear(s.Ch("c_i"), want_ci, 1e-6, "c_i");

  std::vector<double> want_rmat = V(ra);
  for (double v : rb) want_rmat.push_back(v);
  ExpectNear(s.Ch("rmat_i"), want_rmat, 1e-6, "rmat_i");

  // Child: Rz(yaw) Ry(pitch) Rx(roll) Ry(cp) is not a plain Euler triple; the
  // angles must rebuild its matrix.
  const std::vector<double> ri = s.Ch("r_i");
  ExpectNear({ri[0], ri[1], ri[2]}, {roll, pitch, yaw}, 1e-6, "r_i[a]");
  const Mat3 back = Mul(Rz(ri[5]), Mul(Ry(ri[4]), Rx(ri[3])));
  ExpectNear(V(back), V(rb), 1e-5, "r_i[b] rebuilt");
}

// ---- IMU: accelerometer, gyro, theta ------------------------------------------

// A free box on a plane with an IMU site (rotation {IMUQ}) and a touch pad under it.
constexpr const char* kBoxXml = R"(
<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="box" pos="0 0 0.1">
      <freejoint name="root"/>
      <geom type="box" size="0.1 0.1 0.1" density="1000"/>
      <site name="imu" pos="0.02 0.03 0.05" quat="{IMUQ}"/>
      <site name="pad" type="box" pos="0 0 -0.1" size="0.11 0.11 0.02"/>
    </body>
  </worldbody>
  <sensor>
    <accelerometer name="acc" site="imu"/>
    <gyro name="gyro" site="imu"/>
    <touch name="touch" site="pad"/>
  </sensor>
</mujoco>)";

std::string BoxXml(const Quat& imu) { return Subst(kBoxXml, "IMUQ", QuatAttr(imu)); }

TEST(ImuChannels, AccelerometerReadsPlusGAtRestAndZeroInFreeFall) {
  // Site rotations relative to the box, as quaternions and as matrices.
  const std::pair<Quat, Mat3> imus[] = {{Quat{1, 0, 0, 0}, Rz(0.0)},
                                        {QuatY(kPi / 2), Ry(kPi / 2)},
                                        {QMul(QuatZ(0.6), QuatX(-0.4)), Mul(Rz(0.6), Rx(-0.4))}};
  for (const auto& [imu_q, rs] : imus) {
    Scene s(BoxXml(imu_q), "c1_ddot");
    const Vec3 up_g = Apply(Transpose(rs), {0, 0, kG});  // +g up, seen in the site frame

    // At rest on the floor (settled for 1 s).
    s.Steps(500);
    s.Forward();
    s.ResetObs();
    ExpectNear(s.Ch("c1_ddot"), V(up_g), 1e-3, "resting c1_ddot");
    ExpectNear(s.Ch("c1_ddot"), s.Sensor(0), 1e-5, "resting c1_ddot vs accelerometer");

    // Free fall 10 m up, at rest: the accelerometer reads 0.
    mj_resetData(s.model.get(), s.data.get());
    s.d().qpos[2] = 10.0;
    s.Forward();
    s.ResetObs();
    ExpectNear(s.Ch("c1_ddot"), {0, 0, 0}, 1e-6, "free-fall c1_ddot");
    ExpectNear(s.Ch("c1_ddot"), s.Sensor(0), 1e-6, "free-fall vs accelerometer");
  }
}

TEST(ImuChannels, AccelerometerAgreesWithSensorWhileSpinning) {
  // Centripetal terms: a tumbling box in the air, compared with MuJoCo's sensor.
  Scene s(BoxXml(QMul(QuatZ(0.6), QuatX(-0.4))), "c1_ddot,theta_dot");
  s.d().qpos[2] = 3.0;
  const double qvel[6] = {0.5, -1.0, 2.0, 3.0, -2.0, 4.0};
  for (int k = 0; k < 6; ++k) s.d().qvel[k] = qvel[k];
  s.Forward();
  s.ResetObs();
  ExpectNear(s.Ch("c1_ddot"), s.Sensor(0), 1e-5, "c1_ddot vs accelerometer");
  ExpectNear(s.Ch("theta_dot"), s.Sensor(1), 1e-5, "theta_dot vs gyro");
  // Non-trivial: centripetal acceleration of the off-center site is not zero.
  double norm = 0;
  for (double v : s.Ch("c1_ddot")) norm += v * v;
  EXPECT_GT(std::sqrt(norm), 0.1);
}

TEST(ImuChannels, GyroIsTheBodyRateInTheImuFrame) {
  const Quat imu_q = QMul(QuatZ(0.6), QuatX(-0.4));
  const Quat body_q = QMul(QuatY(0.3), QuatX(0.2));
  Scene s(BoxXml(imu_q), "theta_dot,theta,c1_dot,w_i,c_i_dot");
  s.d().qpos[2] = 2.0;
  for (int k = 0; k < 4; ++k) s.d().qpos[3 + k] = body_q[k];
  const Vec3 v = {0.4, -0.7, 1.1};  // free joint: world linear velocity of the body origin
  const Vec3 w = {1.5, -0.5, 2.5};  // free joint: angular velocity in the body frame
  for (int k = 0; k < 3; ++k) {
    s.d().qvel[k] = v[k];
    s.d().qvel[3 + k] = w[k];
  }
  s.Forward();
  s.ResetObs();

  const Mat3 rb = Mul(Ry(0.3), Rx(0.2));
  const Mat3 rs = Mul(Rz(0.6), Rx(-0.4));
  const Mat3 r_imu = Mul(rb, rs);
  ExpectNear(s.Ch("theta_dot"), V(Apply(Transpose(rs), w)), 1e-5, "theta_dot");
  ExpectNear(s.Ch("theta_dot"), s.Sensor(1), 1e-5, "theta_dot vs gyro");
  // theta is the IMU site's orientation.
  double rpy[3];
  MatToEuler(r_imu.data(), rpy);
  ExpectNear(s.Ch("theta"), {rpy[0], rpy[1], rpy[2]}, 1e-5, "theta");
  // C_1 dot: world velocity of the root origin; omega_i in the world frame.
  ExpectNear(s.Ch("c1_dot"), V(v), 1e-5, "c1_dot");
  const Vec3 w_world = Apply(rb, w);
  ExpectNear(s.Ch("w_i"), V(w_world), 1e-5, "w_i");
  // The box's COM is its origin, so C_i dot = v there too.
  ExpectNear(s.Ch("c_i_dot"), V(v), 1e-5, "c_i_dot");
}

TEST(ImuChannels, NoImuSiteUsesTheRootBodyFrame) {
  // Root with an offset COM and no "imu" site: rates in the body frame, COM
  // velocity = v + w x (COM - origin).
  const std::string xml = R"(
<mujoco>
  <worldbody>
    <body name="b" pos="0 0 2">
      <freejoint/>
      <geom type="sphere" size="0.1" pos="0.3 0 0.1"/>
    </body>
  </worldbody>
</mujoco>)";
  Scene s(xml, "theta_dot,theta,c_i_dot,c_i");
  const Quat q = QuatZ(0.7);
  for (int k = 0; k < 4; ++k) s.d().qpos[3 + k] = q[k];
  const Vec3 v = {1.0, 0.5, -0.2}, w = {0.2, -0.3, 1.7};
  for (int k = 0; k < 3; ++k) {
    s.d().qvel[k] = v[k];
    s.d().qvel[3 + k] = w[k];
  }
  s.Forward();
  s.ResetObs();
  ExpectNear(s.Ch("theta_dot"), V(w), 1e-5, "theta_dot");
  ExpectNear(s.Ch("theta"), {0, 0, 0.7}, 1e-6, "theta");
  const Mat3 r = Rz(0.7);
  const Vec3 off = Apply(r, {0.3, 0, 0.1});
  const Vec3 wxr = Cross(Apply(r, w), off);
  ExpectNear(s.Ch("c_i_dot"), {v[0] + wxr[0], v[1] + wxr[1], v[2] + wxr[2]}, 1e-5, "c_i_dot");
  ExpectNear(s.Ch("c_i"), {off[0], off[1], 2.0 + off[2]}, 1e-6, "c_i");
}

// ---- contact flags and counts --------------------------------------------------

TEST(ContactChannels, FlagOnWhenRestingOffInTheAir) {
  Scene s(BoxXml({1, 0, 0, 0}), "contact,contact_count");
  s.Steps(500);  // settle 1 s on the floor
  s.Forward();
  s.ResetObs();
  // A 0.2 m box of density 1000 weighs 8 kg: the pad carries m g.
  EXPECT_NEAR(s.Sensor(2)[0], 8.0 * kG, 0.02 * 8.0 * kG);
  EXPECT_EQ(s.Ch("contact")[0], 1.0);

  mj_resetData(s.model.get(), s.data.get());
  s.d().qpos[2] = 1.1;  // 1 m above its resting height
  s.Forward();
  s.ResetObs();
  EXPECT_EQ(s.Sensor(2)[0], 0.0);
  EXPECT_EQ(s.Ch("contact")[0], 0.0);
  EXPECT_EQ(s.Ch("contact_count")[0], 0.0);
}

TEST(ContactChannels, ThresholdComparesWithTheTouchForce) {
  // Weight 78.5 N: a 50 N threshold is exceeded, a 100 N one is not.
  for (const auto& [threshold, want] : {std::pair{50.0, 1.0}, std::pair{100.0, 0.0}}) {
    char spec[96];
    std::snprintf(spec, sizeof(spec), "contact(contact_threshold=%g),contact_count(contact_threshold=%g)",
                  threshold, threshold);
    Scene s(BoxXml({1, 0, 0, 0}), spec);
    s.Steps(500);
    s.Forward();
    s.ResetObs();
    EXPECT_EQ(s.Ch("contact")[0], want) << "threshold " << threshold;
    EXPECT_EQ(s.Ch("contact_count")[0], want) << "threshold " << threshold;
  }
}

TEST(ContactChannels, CountGrowsByOnePerObservationAndResets) {
  Scene s(BoxXml({1, 0, 0, 0}), "contact_count");
  s.Steps(500);
  s.Forward();
  // o_0 is in contact: it counts once.
  s.ResetObs();
  EXPECT_EQ(s.Ch("contact_count")[0], 1.0);
  for (int k = 1; k <= 5; ++k) {
    s.Steps(1);
    s.ObserveObs({});
    EXPECT_EQ(s.Ch("contact_count")[0], 1.0 + k);
  }
  s.ResetObs();
  EXPECT_EQ(s.Ch("contact_count")[0], 1.0) << "Reset clears the count";

  // In the air the count stays 0 over observations.
  mj_resetData(s.model.get(), s.data.get());
  s.d().qpos[2] = 5.0;
  s.Forward();
  s.ResetObs();
  for (int k = 0; k < 3; ++k) {
    s.Steps(1);
    s.ObserveObs({});
  }
  EXPECT_EQ(s.Ch("contact_count")[0], 0.0);
}

// ---- prev_action and history ---------------------------------------------------

// A welded base with one hinged arm and one motor: q_jt = the hinge angle.
constexpr const char* kArmXml = R"(
<mujoco>
  <worldbody>
    <body name="base" pos="0 0 1">
      <geom type="box" size="0.1 0.1 0.1"/>
      <body name="arm">
        <joint name="hinge" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.02"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="m" joint="hinge" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>)";

TEST(History, LayoutOrderAndOffsets) {
  Scene s(kArmXml, "frame,q_jt,prev_action@h3");
  EXPECT_EQ(s.space->base_dim(), 3);
  EXPECT_EQ(s.space->dim(), 3 * 3 + 2 * 1);
  const auto& lay = s.space->layout();
  ASSERT_EQ(lay.size(), 3u * 3u + 2u);
  const char* names[3] = {"frame", "q_jt", "prev_action"};
  for (int lag = 0; lag < 3; ++lag) {
    for (int c = 0; c < 3; ++c) {
      const ChannelSlice& sl = lay[3 * lag + c];
      EXPECT_EQ(sl.channel, names[c]);
      EXPECT_EQ(sl.lag, lag);
      EXPECT_EQ(sl.offset, 3 * lag + c);
      if (lag > 0) {
        EXPECT_EQ(sl.labels[0].substr(sl.labels[0].size() - 4), "@t-" + std::to_string(lag));
      }
    }
  }
  EXPECT_EQ(lay[9].channel, "action_history");
  EXPECT_EQ(lay[9].lag, 1);
  EXPECT_EQ(lay[9].offset, 9);
  EXPECT_EQ(lay[10].lag, 2);
  EXPECT_EQ(lay[10].offset, 10);
  EXPECT_EQ(s.space->Labels().size(), 11u);
}

TEST(History, ShiftsFramesAndActionsAndResetClears) {
  Scene s(kArmXml, "frame,q_jt,prev_action@h3");
  // q_jt is set by hand before each observation, so its value is known.
  const float q[4] = {0.1f, -0.2f, 0.3f, -0.4f};
  const float a[4] = {0.0f, 0.5f, -0.25f, 0.75f};  // a[k] applied before o_k
  s.d().qpos[0] = q[0];
  s.ResetObs();
  for (int lag = 0; lag < 3; ++lag) {
    EXPECT_EQ(s.Ch("frame", lag)[0], 0.0);
    EXPECT_FLOAT_EQ(s.Ch("q_jt", lag)[0], q[0]);
    EXPECT_EQ(s.Ch("prev_action", lag)[0], 0.0);
  }
  EXPECT_EQ(s.Ch("action_history", 1)[0], 0.0);
  EXPECT_EQ(s.Ch("action_history", 2)[0], 0.0);

  for (int t = 1; t <= 3; ++t) {
    s.d().qpos[0] = q[t];
    s.ObserveObs({a[t]});
  }
  // o_3, o_2, o_1 in order.
  for (int lag = 0; lag < 3; ++lag) {
    EXPECT_EQ(s.Ch("frame", lag)[0], 3.0 - lag);
    EXPECT_FLOAT_EQ(s.Ch("q_jt", lag)[0], q[3 - lag]);
    EXPECT_EQ(s.Ch("prev_action", lag)[0], a[3 - lag]);
  }
  // a_{t-1} = a3, a_{t-2} = a2.
  EXPECT_EQ(s.Ch("action_history", 1)[0], a[3]);
  EXPECT_EQ(s.Ch("action_history", 2)[0], a[2]);

  // Reset: every frame is o_0 of the new state, actions are zero.
  s.d().qpos[0] = 0.9;
  s.ResetObs();
  for (int lag = 0; lag < 3; ++lag) {
    EXPECT_EQ(s.Ch("frame", lag)[0], 0.0);
    EXPECT_FLOAT_EQ(s.Ch("q_jt", lag)[0], 0.9f);
    EXPECT_EQ(s.Ch("prev_action", lag)[0], 0.0);
  }
  EXPECT_EQ(s.Ch("action_history", 1)[0], 0.0);
  EXPECT_EQ(s.Ch("action_history", 2)[0], 0.0);
}

// ---- root channels on the hopper: planar joints make them readable from qpos ----

TEST(RootChannels, HopperRootChannelsFollowThePlanarJoints) {
  auto task = TaskModel::Load("hopper");
  auto space = ObservationSpace::Build(
      *task, ParseSpaceSpec("q_jt,q_jt_dot,q,q_dot,theta,theta_dot,c1,z,x,c1_dot,t,frame"));
  Env env(task, space);
  env.Reset(7);
  Rng rng(11);
  auto ch = [&](std::string_view name) {
    const ChannelSlice* sl = space->Find(name)[0];
    auto o = env.observation();
    return std::vector<double>(o.begin() + sl->offset, o.begin() + sl->offset + sl->size);
  };
  const double dt = 0.002 * 4;
  int k = 0;  // steps since the last reset
  for (int n = 0; n < 300; ++n) {
    ++k;
    std::vector<float> a(3);
    for (float& v : a) v = static_cast<float>(rng.Uniform(-1, 1));
    const StepResult r = env.Step(a);
    const mjtNum* qp = env.data().qpos;
    const mjtNum* qv = env.data().qvel;
    // torso z = 1.25 + (rootz - ref 1.25) = qpos[1]; rooty rotates about +y.
    ExpectNear(ch("q_jt"), {qp[3], qp[4], qp[5]}, 1e-6, "q_jt");
    ExpectNear(ch("q_jt_dot"), {qv[3], qv[4], qv[5]}, 1e-5, "q_jt_dot");
    ExpectNear(ch("q"), {qp[1], qp[2], qp[3], qp[4], qp[5]}, 1e-6, "q");
    ExpectNear(ch("q_dot"), std::vector<double>(qv, qv + 6), 1e-5, "q_dot");
    ExpectNear(ch("theta"), {0, qp[2], 0}, 1e-5, "theta");
    ExpectNear(ch("theta_dot"), {0, qv[2], 0}, 1e-5, "theta_dot");
    ExpectNear(ch("c1"), {0, qp[1]}, 1e-6, "c1");
    ExpectNear(ch("z"), {qp[1]}, 1e-6, "z");
    ExpectNear(ch("x"), {qp[0]}, 1e-6, "x");
    ExpectNear(ch("c1_dot"), {qv[0], 0, qv[1]}, 1e-5, "c1_dot");
    EXPECT_NEAR(ch("t")[0], k * dt, 1e-6);
    EXPECT_EQ(ch("frame")[0], k);
    if (r.terminated || r.truncated) {
      env.Reset();
      k = 0;
    }
  }
}

TEST(NoiseChannel, SizedUniformAndSeeded) {
  auto task = TaskModel::Load("hopper");
  auto space = ObservationSpace::Build(*task, ParseSpaceSpec("noise(dim=4)"));
  ASSERT_EQ(space->dim(), 4);
  Env a(task, space), b(task, space), c(task, space);
  a.Reset(3);
  b.Reset(3);
  c.Reset(4);
  std::vector<float> first(a.observation().begin(), a.observation().end());
  EXPECT_EQ(first, std::vector<float>(b.observation().begin(), b.observation().end()));
  EXPECT_NE(first, std::vector<float>(c.observation().begin(), c.observation().end()));
  double sum = 0.0;
  int n = 0;
  const std::vector<float> zero(3, 0.0f);
  for (int k = 0; k < 200; ++k) {
    const StepResult r = a.Step(zero);
    for (float v : r.observation) {
      EXPECT_GE(v, -1.0f);
      EXPECT_LE(v, 1.0f);
      sum += v;
      ++n;
    }
    if (r.terminated || r.truncated) a.Reset();
  }
  // Mean of U(-1, 1) over 800 draws: 0 +- 4 sigma (sigma = 1/sqrt(3 * 800)).
  EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(3.0 * n));
}

}  // namespace
}  // namespace obspace
