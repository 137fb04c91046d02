search: paper_g4
task: strider
seed: 1
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, height]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_gyro,z"
score: 37.697637586764927
