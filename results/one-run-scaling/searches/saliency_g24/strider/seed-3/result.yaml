search: saliency_g24
task: strider
seed: 3
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, root_velocity, height, previous_action, vel_hip_f, vel_knee_f, vel_hip_b, vel_knee_b, accelerometer, touch_f, touch_b, orientation, angular_velocity, contact, acceleration, joint_velocity, body_velocities, body_rates, body_angles, contact_count, forward_position]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_gyro,c1_dot,z,prev_action,sensor:vel_hip_f,sensor:vel_knee_f,sensor:vel_hip_b,sensor:vel_knee_b,sensor:imu_acc,sensor:touch_f,sensor:touch_b,theta,theta_dot,contact,c1_ddot,q_jt_dot,c_i_dot,w_i,r_i,contact_count,x"
score: 1
method: saliency
selector_trial: 9827faf01f731def
selector_steps: 5000
saliency_threshold: 0.25
saliency_states: 4096
saliency_reference: start
saliency_samples: 4096
evaluation_steps: 0
evaluation_seconds: 3.647
