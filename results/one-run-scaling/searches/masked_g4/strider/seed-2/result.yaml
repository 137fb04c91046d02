search: masked_g4
task: strider
seed: 2
metric: all
grouping: custom
K: 5000
selected_groups: [height, root_velocity, gyro]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,z,c1_dot,sensor:imu_gyro"
score: 52.526996701462885
method: masked
selector_trial: 76bca94fec8b705a
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 1073
evaluation_seconds: 3.355
