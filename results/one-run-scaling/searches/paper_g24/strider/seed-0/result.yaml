search: paper_g24
task: strider
seed: 0
metric: all
grouping: custom
K: 5000
selected_groups: [contact, gyro, angular_velocity, quaternion, body_velocities]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,contact,sensor:imu_gyro,theta_dot,sensor:imu_quat,c_i_dot"
score: 43.834736247081153
