search: masked_g24
task: strider
seed: 1
metric: all
grouping: custom
K: 5000
selected_groups: [body_angles, contact, body_positions, accelerometer, angular_velocity, acceleration, height, vel_knee_f]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,r_i,contact,c_i,sensor:imu_acc,theta_dot,c1_ddot,z,sensor:vel_knee_f"
score: 80.315161344644906
method: masked
selector_trial: ac0dd135665dc253
selector_steps: 5000
mask_rate: 0.5
mask_margin: 0
evaluation_steps: 15496
evaluation_seconds: 13.739
