search: fast_g24
task: strider
seed: 3
metric: all
grouping: custom
K: 5000
selected_groups: [quaternion, gyro, body_rates]
selected_space: "sensor:enc_hip_f,sensor:imu_quat,sensor:imu_gyro,w_i"
score: 36.234474511990854
race: "0.25:0.1,0.5:0.05"
candidate_steps: 96250
