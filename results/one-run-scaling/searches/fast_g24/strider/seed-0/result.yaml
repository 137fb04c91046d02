search: fast_g24
task: strider
seed: 0
metric: all
grouping: custom
K: 5000
selected_groups: [contact, gyro, quaternion, height]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,contact,sensor:imu_gyro"
score: 38.859311834370246
race: "0.25:0.1,0.5:0.05"
candidate_steps: 170000
