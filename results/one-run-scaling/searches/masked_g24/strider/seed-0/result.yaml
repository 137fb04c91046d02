search: masked_g24
task: strider
seed: 0
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, contact, vel_knee_b, touch_f, quaternion, vel_knee_f]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_gyro,contact,sensor:vel_knee_b,sensor:touch_f,sensor:imu_quat,sensor:vel_knee_f"
score: 84.003670105376699
method: masked
selector_trial: 694a4e2e4fa5a62a
selector_steps: 5000
mask_rate: 0.5
mask_margin: 0
evaluation_steps: 10986
evaluation_seconds: 9.381
