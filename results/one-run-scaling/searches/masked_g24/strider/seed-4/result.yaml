search: masked_g24
task: strider
seed: 4
metric: all
grouping: custom
K: 5000
selected_groups: [quaternion, forward_position, root_position, previous_action, vel_hip_b]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_quat,x,c1,prev_action,sensor:vel_hip_b"
score: 84.220639880755087
method: masked
selector_trial: fb0b5f26f7fc746e
selector_steps: 5000
mask_rate: 0.5
mask_margin: 0
evaluation_steps: 18169
evaluation_seconds: 9.884
