search: masked_g8
task: strider
seed: 1
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, vel_hip_b, vel_knee_f, previous_action, height]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_gyro,sensor:vel_hip_b,sensor:vel_knee_f,prev_action,z"
score: 256.36653931875088
method: masked
selector_trial: b4dcc9b4646fcbd1
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 4961
evaluation_seconds: 3.897
