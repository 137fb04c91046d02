search: masked_g8
task: strider
seed: 2
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, root_velocity]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_gyro,c1_dot"
score: 83.697272731077163
method: masked
selector_trial: 0ed3ee466ee60216
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 3298
evaluation_seconds: 13.942
