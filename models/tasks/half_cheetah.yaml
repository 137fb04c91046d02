# HalfCheetah-v4 as a task file. This file is the registered task "half_cheetah": its
# rules live here and nowhere else (docs/tasks.md explains every key). It
# gives the numbers of a C++ transcription of Gymnasium's formulas bit for
# bit (tests/tasks/task_file_test.cc).
name: half_cheetah
gym_id: HalfCheetah-v4
model: ../half_cheetah.xml
frame_skip: 5
max_episode_steps: 1000
# What a --model must have (the rules read these by position and name):
requires: {joints_at: {rootx: 0, rootz: 1, rooty: 2}, joints: [bthigh, bshin, bfoot, fthigh, fshin, ffoot], actuators: 6}
reward:
  - {term: forward_velocity, name: forward, weight: 1}
  - {term: ctrl_cost, weight: 0.1}
# No healthy condition: it never terminates.
reset:
  qpos_noise: {uniform: 0.1}
  qvel_noise: {normal: 0.1}
observation:                             # Gym's 17: qpos[1:], qvel (not clipped)
  - {qpos: "1:"}
  - {qvel: ":"}
