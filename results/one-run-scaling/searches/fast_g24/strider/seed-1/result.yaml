search: fast_g24
task: strider
seed: 1
metric: all
grouping: custom
K: 5000
selected_groups: [body_angles, body_velocities, previous_action, vel_hip_b]
selected_space: "r_i,c_i_dot,sensor:vel_hip_b"
score: 41.581407796886957
race: "0.25:0.1,0.5:0.05"
candidate_steps: 137500
