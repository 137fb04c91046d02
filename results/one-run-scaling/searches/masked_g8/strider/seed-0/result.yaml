search: masked_g8
task: strider
seed: 0
metric: all
grouping: custom
K: 5000
selected_groups: [root_velocity, vel_knee_b]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,c1_dot,sensor:vel_knee_b"
score: 57.53713434839257
method: masked
selector_trial: fa788e111a4cfb3c
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 4140
evaluation_seconds: 1.476
