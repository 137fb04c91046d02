search: gates_g24
task: strider
seed: 4
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, root_velocity, height, previous_action, vel_hip_f, vel_knee_f, vel_hip_b, vel_knee_b, accelerometer, quaternion, touch_f, touch_b, orientation, angular_velocity, root_position, contact, acceleration, joint_velocity, body_positions, body_velocities, body_rates, body_angles, contact_count, forward_position]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_gyro,c1_dot,z,prev_action,sensor:vel_hip_f,sensor:vel_knee_f,sensor:vel_hip_b,sensor:vel_knee_b,sensor:imu_acc,sensor:imu_quat,sensor:touch_f,sensor:touch_b,theta,theta_dot,c1,contact,c1_ddot,q_jt_dot,c_i,c_i_dot,w_i,r_i,contact_count,x"
score: 1
method: gates
selector_trial: fdceff1b856edeee
selector_steps: 5000
gate_penalty: 0.10000000000000001
gate_threshold: 0.10000000000000001
evaluation_steps: 0
evaluation_seconds: 0.000
