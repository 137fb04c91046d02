search: masked_g16
task: strider
seed: 1
metric: all
grouping: custom
K: 5000
selected_groups: [angular_velocity, contact, vel_knee_f, vel_knee_b, root_velocity, quaternion, vel_hip_f]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,theta_dot,contact,sensor:vel_knee_f,sensor:vel_knee_b,c1_dot,sensor:imu_quat,sensor:vel_hip_f"
score: 129.43741098942451
method: masked
selector_trial: b5c07336680f253a
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 10938
evaluation_seconds: 1.709
