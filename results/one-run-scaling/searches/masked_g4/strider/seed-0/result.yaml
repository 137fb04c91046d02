search: masked_g4
task: strider
seed: 0
metric: all
grouping: custom
K: 5000
selected_groups: [height, root_velocity]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,z,c1_dot"
score: 55.609702695563215
method: masked
selector_trial: 22428255db182008
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 1748
evaluation_seconds: 0.841
