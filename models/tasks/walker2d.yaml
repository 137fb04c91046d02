# Walker2d-v4 as a task file. This file is the registered task "walker2d": its
# rules live here and nowhere else (docs/tasks.md explains every key). It
# gives the numbers of a C++ transcription of Gymnasium's formulas bit for
# bit (tests/tasks/task_file_test.cc).
name: walker2d
gym_id: Walker2d-v4
model: ../walker2d.xml
frame_skip: 4
max_episode_steps: 1000
# What a --model must have (the rules read these by position and name):
requires: {joints_at: {rootx: 0, rootz: 1, rooty: 2}, joints: [thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint], actuators: 6}
reward:
  - {term: forward_velocity, name: forward, weight: 1}
  - {term: healthy, weight: 1}
  - {term: ctrl_cost, weight: 1.0e-3}
healthy:
  - {qpos: rootz, range: [0.8, 2.0]}
  - {qpos: rooty, range: [-1, 1]}
terminate_when_unhealthy: true
reset:
  qpos_noise: {uniform: 5.0e-3}
  qvel_noise: {uniform: 5.0e-3}
observation:                             # Gym's 17: qpos[1:], clip(qvel, -10, 10)
  - {qpos: "1:"}
  - {qvel: ":", clip: 10}
