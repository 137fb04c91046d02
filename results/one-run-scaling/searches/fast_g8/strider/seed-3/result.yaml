search: fast_g8
task: strider
seed: 3
metric: all
grouping: custom
K: 5000
selected_groups: [vel_knee_b, height]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_b,sensor:vel_knee_b"
score: 31.397490948333864
race: "0.25:0.1,0.5:0.05"
candidate_steps: 42500
