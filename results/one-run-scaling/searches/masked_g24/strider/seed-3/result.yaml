search: masked_g24
task: strider
seed: 3
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, forward_position, touch_f, root_position, previous_action, quaternion, vel_knee_f]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_gyro,x,sensor:touch_f,c1,prev_action,sensor:imu_quat,sensor:vel_knee_f"
score: 83.729109628186805
method: masked
selector_trial: 51455002aab21c61
selector_steps: 5000
mask_rate: 0.5
mask_margin: 0
evaluation_steps: 20201
evaluation_seconds: 23.105
