<!-- obspace Strider: a small planar robot that Gym does not have, for
     searching a robot's own sensors. A horizontal torso (capsule, 0.4 m) on
     planar root joints (rootx, rootz, rooty) with a front and a back leg, each
     a hip and a knee (hinges about y) driven by motors. Its sensors are what
     such a robot carries: an IMU at the torso's centre (accelerometer, gyro,
     orientation quaternion), joint encoders (position and velocity) and a
     touch sensor under each foot. The noise attributes are the datasheet
     figures a user would write down; MuJoCo records them, obspace shows them. -->
<mujoco model="strider">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option integrator="RK4" timestep="0.004"/>
  <default>
    <joint armature="0.01" damping="0.2" limited="true"/>
    <geom conaffinity="1" condim="3" contype="1" density="1000" friction="0.9 0.05 0.05" rgba="0.5 0.6 0.8 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="25"/>
    <site type="sphere" size="0.035" rgba="0.9 0.3 0.3 0.4"/>
  </default>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" pos="0 0 0" size="40 40 0.1" rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 0.6">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false" armature="0" damping="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" ref="0.6" limited="false" armature="0" damping="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false" armature="0" damping="0"/>
      <geom name="torso_geom" type="capsule" size="0.05" fromto="-0.2 0 0 0.2 0 0"/>
      <site name="imu" pos="0 0 0" size="0.02"/>
      <body name="front_thigh" pos="0.15 0 0">
        <joint name="hip_f" type="hinge" axis="0 1 0" range="-60 60"/>
        <geom name="front_thigh_geom" type="capsule" size="0.03" fromto="0 0 0 0 0 -0.25"/>
        <body name="front_shin" pos="0 0 -0.25">
          <joint name="knee_f" type="hinge" axis="0 1 0" range="-120 0"/>
          <geom name="front_shin_geom" type="capsule" size="0.025" fromto="0 0 0 0 0 -0.25"/>
          <site name="foot_f" pos="0 0 -0.25"/>
        </body>
      </body>
      <body name="back_thigh" pos="-0.15 0 0">
        <joint name="hip_b" type="hinge" axis="0 1 0" range="-60 60"/>
        <geom name="back_thigh_geom" type="capsule" size="0.03" fromto="0 0 0 0 0 -0.25"/>
        <body name="back_shin" pos="0 0 -0.25">
          <joint name="knee_b" type="hinge" axis="0 1 0" range="0 120"/>
          <geom name="back_shin_geom" type="capsule" size="0.025" fromto="0 0 0 0 0 -0.25"/>
          <site name="foot_b" pos="0 0 -0.25"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="hip_f" joint="hip_f"/>
    <motor name="knee_f" joint="knee_f"/>
    <motor name="hip_b" joint="hip_b"/>
    <motor name="knee_b" joint="knee_b"/>
  </actuator>
  <sensor>
    <accelerometer name="imu_acc" site="imu" noise="0.05"/>
    <gyro name="imu_gyro" site="imu" noise="0.01"/>
    <framequat name="imu_quat" objtype="site" objname="imu" noise="0.001"/>
    <jointpos name="enc_hip_f" joint="hip_f" noise="0.001"/>
    <jointpos name="enc_knee_f" joint="knee_f" noise="0.001"/>
    <jointpos name="enc_hip_b" joint="hip_b" noise="0.001"/>
    <jointpos name="enc_knee_b" joint="knee_b" noise="0.001"/>
    <jointvel name="vel_hip_f" joint="hip_f" noise="0.02"/>
    <jointvel name="vel_knee_f" joint="knee_f" noise="0.02"/>
    <jointvel name="vel_hip_b" joint="hip_b" noise="0.02"/>
    <jointvel name="vel_knee_b" joint="knee_b" noise="0.02"/>
    <touch name="touch_f" site="foot_f"/>
    <touch name="touch_b" site="foot_b"/>
  </sensor>
</mujoco>
