search: paper_g16
task: strider
seed: 0
metric: all
grouping: custom
K: 5000
selected_groups: [orientation, angular_velocity, root_position]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,theta_dot"
score: 36.200711439390638
