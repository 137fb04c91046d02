search: gates_g16
task: strider
seed: 1
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, root_velocity, height, previous_action, vel_hip_f, vel_knee_f, vel_hip_b, vel_knee_b, accelerometer, quaternion, touch_f, touch_b, orientation, angular_velocity, root_position, contact]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_gyro,c1_dot,z,prev_action,sensor:vel_hip_f,sensor:vel_knee_f,sensor:vel_hip_b,sensor:vel_knee_b,sensor:imu_acc,sensor:imu_quat,sensor:touch_f,sensor:touch_b,theta,theta_dot,c1,contact"
score: 1
method: gates
selector_trial: d966deaae9fbed5a
selector_steps: 5000
gate_penalty: 0.10000000000000001
gate_threshold: 0.10000000000000001
evaluation_steps: 0
evaluation_seconds: 0.000
