search: masked_g16
task: strider
seed: 2
metric: all
grouping: custom
K: 5000
selected_groups: [root_position, previous_action, quaternion, root_velocity]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,c1,prev_action,sensor:imu_quat,c1_dot"
score: 98.732119319774384
method: masked
selector_trial: 4bc63da2d28388b9
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 8503
evaluation_seconds: 1.452
