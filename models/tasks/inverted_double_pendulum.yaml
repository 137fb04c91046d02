# InvertedDoublePendulum-v4 as a task file. This file is the registered task
# "inverted_double_pendulum": its rules live here and nowhere else
# (docs/tasks.md explains every key). It gives the numbers of a C++
# transcription of Gymnasium's formulas bit for bit
# (tests/tasks/task_file_test.cc).
name: inverted_double_pendulum
gym_id: InvertedDoublePendulum-v4
model: ../inverted_double_pendulum.xml
frame_skip: 5
max_episode_steps: 1000
paper_hidden: [64, 64]
# What a --model must have (the rules read these by position and name):
requires: {sites: [tip], joints_at: {slider: 0, hinge: 1, hinge2: 2}, actuators: 1}
reward:
  # 10 - (0.01 x_tip^2 + (z_tip - 2)^2) - (1e-3 qvel[1]^2 + 5e-3 qvel[2]^2)
  - {term: alive, name: alive_bonus, weight: 10}
  - {term: distance_cost, name: distance_penalty, site: tip, axes: {x: 0.01, z: 1}, target: {z: 2}}
  - {term: state_cost, name: velocity_penalty, qvel: [hinge, hinge2], coef: [1.0e-3, 5.0e-3]}
healthy:
  - {site: tip, axis: z, range: [1, .inf]}    # terminated when z_tip <= 1
terminate_when_unhealthy: true
reset:
  qpos_noise: {uniform: 0.1}
  qvel_noise: {normal: 0.1}
observation:                             # Gym's 11
  - {qpos: 0}
  - {qpos: "1:", fn: sin}
  - {qpos: "1:", fn: cos}
  - {qvel: ":", clip: 10}
  - {qfrc_constraint: ":", clip: 10}
