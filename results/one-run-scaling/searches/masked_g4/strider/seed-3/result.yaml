search: masked_g4
task: strider
seed: 3
metric: all
grouping: custom
K: 5000
selected_groups: [height, previous_action]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,z,prev_action"
score: 69.61545810234314
method: masked
selector_trial: cec23a56377f735f
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 1524
evaluation_seconds: 0.602
