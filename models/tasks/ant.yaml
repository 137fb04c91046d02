# Ant-v4 (Gymnasium's defaults), a robot obspace knows only from files:
# ../ant.xml and this task file. docs/tasks.md explains every key.
name: ant
gym_id: Ant-v4
model: ../ant.xml
frame_skip: 5                            # dt = 0.05
max_episode_steps: 1000
forward: {body: torso, axis: x}          # Gym: the torso's xpos, as mjData holds it after the step
reward:
  - {term: forward_velocity, name: forward, weight: 1}
  - {term: healthy, weight: 1}
  - {term: ctrl_cost, weight: 0.5}
  # Gym's use_contact_forces=True adds the contact cost (and contact forces
  # to the observation: {cfrc_ext: "1:", clip: 1}):
  # - {term: contact_cost, weight: 5.0e-4, range: [-1, 1]}
healthy:                                 # Gym: finite state and 0.2 <= z <= 1.0
  - {qpos: ":", finite: true}
  - {qvel: ":", finite: true}
  - {qpos: 2, range: [0.2, 1.0], closed: true}
terminate_when_unhealthy: true
reset:
  qpos_noise: {uniform: 0.1}
  qvel_noise: {normal: 0.1}
observation:                             # Gym's 27: qpos[2:] (13), qvel (14)
  - {qpos: "2:"}
  - {qvel: ":"}
