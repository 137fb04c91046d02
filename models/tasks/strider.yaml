# Strider: a small planar robot defined only by files (../strider.xml and
# this task file), whose RS is made of its own sensors. docs/tasks.md.
name: strider
model: ../strider.xml
frame_skip: 5                            # dt = 0.02
max_episode_steps: 1000
reward:
  - {term: forward_velocity, name: forward, weight: 1}
  - {term: healthy, weight: 1}
  - {term: ctrl_cost, weight: 1.0e-3}
healthy:
  - {qpos: rootz, range: [0.3, .inf]}
  - {qpos: rooty, range: [-0.8, 0.8]}
terminate_when_unhealthy: true
reset:
  qpos_noise: {uniform: 0.01}
  qvel_noise: {uniform: 0.01}
observation:                             # Gym's convention: qpos[1:], clip(qvel, -10, 10)
  - {qpos: "1:"}
  - {qvel: ":", clip: 10}
presets:
  # What the robot measures: encoders and the IMU. The paper's presets built
  # on RS (rs+c, ours, ours+x) follow: ours = this RS + z + c1_dot.
  rs: [sensor:enc_hip_f, sensor:enc_knee_f, sensor:enc_hip_b, sensor:enc_knee_b,
       sensor:vel_hip_f, sensor:vel_knee_f, sensor:vel_hip_b, sensor:vel_knee_b,
       sensor:imu_gyro, sensor:imu_acc, sensor:imu_quat]
groups:
  # The search's candidates on this robot, added a group at a time.
  feet: [sensor:touch_f, sensor:touch_b]
  height: [z]
  root_velocity: [c1_dot]
  previous_action: [prev_action]
