<!-- obspace Walker2d: equivalent to Gymnasium Walker2d-v4 (walker2d.xml), written in
     local body coordinates. RK4, dt 0.002, 6 motors with gear 100. The left foot
     has friction 1.9 (the -v4 asymmetry). Sites at toe and heel of each foot (no
     mass, no collision) serve the paper's contact channel. -->
<mujoco model="walker2d">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option integrator="RK4" timestep="0.002"/>
  <default>
    <joint armature="0.01" damping="0.1" limited="true"/>
    <geom conaffinity="0" condim="3" contype="1" density="1000" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
    <site type="sphere" rgba="0.2 0.8 0.2 0.4"/>
  </default>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" pos="0 0 0" size="40 40 40" conaffinity="1" condim="3" friction="0.7 0.1 0.1"
          rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 1.25">
      <joint name="rootx" type="slide" axis="1 0 0" pos="0 0 0" limited="false" armature="0" damping="0" stiffness="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" pos="0 0 0" ref="1.25" limited="false" armature="0" damping="0" stiffness="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" pos="0 0 0" limited="false" armature="0" damping="0" stiffness="0"/>
      <geom name="torso_geom" type="capsule" size="0.05" fromto="0 0 0.2 0 0 -0.2" friction="0.9"/>
      <site name="imu" pos="0 0 0" size="0.02"/>
      <body name="thigh" pos="0 0 -0.2">
        <joint name="thigh_joint" type="hinge" axis="0 -1 0" pos="0 0 0" range="-150 0"/>
        <geom name="thigh_geom" type="capsule" size="0.05" fromto="0 0 0 0 0 -0.45" friction="0.9"/>
        <body name="leg" pos="0 0 -0.7">
          <joint name="leg_joint" type="hinge" axis="0 -1 0" pos="0 0 0.25" range="-150 0"/>
          <geom name="leg_geom" type="capsule" size="0.04" fromto="0 0 0.25 0 0 -0.25" friction="0.9"/>
          <body name="foot" pos="0.2 0 -0.35">
            <joint name="foot_joint" type="hinge" axis="0 -1 0" pos="-0.2 0 0.1" range="-45 45"/>
            <geom name="foot_geom" type="capsule" size="0.06" fromto="-0.2 0 0.1 0 0 0.1" friction="0.9"/>
            <site name="foot_toe" pos="0 0 0.1" size="0.08"/>
            <site name="foot_heel" pos="-0.2 0 0.1" size="0.08"/>
          </body>
        </body>
      </body>
      <body name="thigh_left" pos="0 0 -0.2">
        <joint name="thigh_left_joint" type="hinge" axis="0 -1 0" pos="0 0 0" range="-150 0"/>
        <geom name="thigh_left_geom" type="capsule" size="0.05" fromto="0 0 0 0 0 -0.45" friction="0.9"/>
        <body name="leg_left" pos="0 0 -0.7">
          <joint name="leg_left_joint" type="hinge" axis="0 -1 0" pos="0 0 0.25" range="-150 0"/>
          <geom name="leg_left_geom" type="capsule" size="0.04" fromto="0 0 0.25 0 0 -0.25" friction="0.9"/>
          <body name="foot_left" pos="0.2 0 -0.35">
            <joint name="foot_left_joint" type="hinge" axis="0 -1 0" pos="-0.2 0 0.1" range="-45 45"/>
            <geom name="foot_left_geom" type="capsule" size="0.06" fromto="-0.2 0 0.1 0 0 0.1" friction="1.9"
                  rgba="0.7 0.3 0.6 1"/>
            <site name="foot_left_toe" pos="0 0 0.1" size="0.08"/>
            <site name="foot_left_heel" pos="-0.2 0 0.1" size="0.08"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="thigh_joint" joint="thigh_joint" gear="100"/>
    <motor name="leg_joint" joint="leg_joint" gear="100"/>
    <motor name="foot_joint" joint="foot_joint" gear="100"/>
    <motor name="thigh_left_joint" joint="thigh_left_joint" gear="100"/>
    <motor name="leg_left_joint" joint="leg_left_joint" gear="100"/>
    <motor name="foot_left_joint" joint="foot_left_joint" gear="100"/>
  </actuator>
  <sensor>
    <touch name="touch_foot_toe" site="foot_toe"/>
    <touch name="touch_foot_heel" site="foot_heel"/>
    <touch name="touch_foot_left_toe" site="foot_left_toe"/>
    <touch name="touch_foot_left_heel" site="foot_left_heel"/>
  </sensor>
</mujoco>
