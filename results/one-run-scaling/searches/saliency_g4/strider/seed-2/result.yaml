search: saliency_g4
task: strider
seed: 2
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, root_velocity, previous_action]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_gyro,c1_dot,prev_action"
score: 1
method: saliency
selector_trial: 77ee6a0ee1d31c2f
selector_steps: 5000
saliency_threshold: 0.25
saliency_states: 4096
saliency_samples: 4096
evaluation_steps: 0
evaluation_seconds: 0.239
