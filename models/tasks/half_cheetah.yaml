# HalfCheetah-v4 as a task file: the same numbers as the built-in C++ task
# "half_cheetah", bit for bit (tests/tasks/task_file_test.cc). docs/tasks.md.
name: half_cheetah
gym_id: HalfCheetah-v4
model: ../half_cheetah.xml
frame_skip: 5
max_episode_steps: 1000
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
