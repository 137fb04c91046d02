search: masked_g8
task: strider
seed: 3
metric: all
grouping: custom
K: 5000
selected_groups: [vel_knee_b, vel_hip_f, root_velocity]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:vel_knee_b,sensor:vel_hip_f,c1_dot"
score: 71.125704686243665
method: masked
selector_trial: f67aaccbb3533c8b
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 4562
evaluation_seconds: 4.902
