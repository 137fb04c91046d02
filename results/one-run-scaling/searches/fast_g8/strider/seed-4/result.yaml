search: fast_g8
task: strider
seed: 4
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, vel_knee_b]
selected_space: "sensor:vel_knee_b"
score: 34.684990503912402
race: "0.25:0.1,0.5:0.05"
candidate_steps: 55000
