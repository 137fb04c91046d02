search: fast_g16
task: strider
seed: 1
metric: all
grouping: custom
K: 5000
selected_groups: [angular_velocity, contact, root_velocity]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_b,contact"
score: 39.423477841679194
race: "0.25:0.1,0.5:0.05"
candidate_steps: 65000
