search: gates_g4
task: strider
seed: 1
metric: all
grouping: custom
K: 5000
selected_groups: [gyro, root_velocity, height, previous_action]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_gyro,c1_dot,z,prev_action"
score: 1
method: gates
selector_trial: 793fe956f8075d45
selector_steps: 5000
gate_penalty: 0.10000000000000001
gate_threshold: 0.10000000000000001
evaluation_steps: 0
evaluation_seconds: 0.000
