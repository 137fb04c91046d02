search: fast_g8
task: strider
seed: 0
metric: all
grouping: custom
K: 5000
selected_groups: [previous_action, root_velocity, height]
selected_space: "sensor:enc_knee_f,c1_dot,z"
score: 35.350246053829338
race: "0.25:0.1,0.5:0.05"
candidate_steps: 60000
