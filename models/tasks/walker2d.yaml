# Walker2d-v4 as a task file: the same numbers as the built-in C++ task
# "walker2d", bit for bit (tests/tasks/task_file_test.cc). docs/tasks.md.
name: walker2d
gym_id: Walker2d-v4
model: ../walker2d.xml
frame_skip: 4
max_episode_steps: 1000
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
