search: search
task: strider
seed: 0
metric: all
grouping: semantic
K: 5000
selected_groups: [root_velocity, previous_action]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_knee_b,sensor:vel_hip_f,sensor:vel_knee_f,sensor:vel_hip_b,sensor:vel_knee_b,sensor:imu_gyro,sensor:imu_acc,c1_dot,prev_action"
score: 38.348474451662995
