# Hopper-v4 as a task file. It gives the same observations, rewards,
# terminations and truncations as the built-in C++ task "hopper", bit for bit
# (tests/tasks/task_file_test.cc). docs/tasks.md explains every key.
name: hopper
gym_id: Hopper-v4
model: ../hopper.xml
frame_skip: 4
max_episode_steps: 1000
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
