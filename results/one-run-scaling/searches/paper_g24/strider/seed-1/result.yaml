search: paper_g24
task: strider
seed: 1
metric: all
grouping: custom
K: 5000
selected_groups: [body_angles, previous_action, body_velocities, body_positions, accelerometer]
selected_space: "r_i,c_i_dot,sensor:imu_acc"
score: 45.592865679774782
