# Hopper-v4 as a task file. This file is the registered task "hopper": its
# rules live here and nowhere else (docs/tasks.md explains every key). It
# gives the numbers of a C++ transcription of Gymnasium's formulas bit for
# bit (tests/tasks/task_file_test.cc).
name: hopper
gym_id: Hopper-v4
model: ../hopper.xml
frame_skip: 4
max_episode_steps: 1000
# What a --model must have (the rules read these by position and name):
requires: {joints_at: {rootx: 0, rootz: 1, rooty: 2}, joints: [thigh_joint, leg_joint, foot_joint], actuators: 3}
reward:
  - {term: forward_velocity, name: forward, weight: 1}
  - {term: healthy, weight: 1}           # paid on every step, the terminal one too (-v4)
  - {term: ctrl_cost, weight: 1.0e-3}
healthy:
  - {qpos: "2:", range: [-100, 100]}
  - {qvel: ":", range: [-100, 100]}
  - {qpos: rootz, range: [0.7, .inf]}
  - {qpos: rooty, range: [-0.2, 0.2]}
terminate_when_unhealthy: true
reset:
  qpos_noise: {uniform: 5.0e-3}
  qvel_noise: {uniform: 5.0e-3}
observation:                             # Gym's 11: qpos[1:], clip(qvel, -10, 10)
  - {qpos: "1:"}
  - {qvel: ":", clip: 10}
