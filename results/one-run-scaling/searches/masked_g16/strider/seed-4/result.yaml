search: masked_g16
task: strider
seed: 4
metric: all
grouping: custom
K: 5000
selected_groups: [accelerometer, angular_velocity, orientation, contact]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:imu_acc,theta_dot,theta,contact"
score: 63.578796061187305
method: masked
selector_trial: b6a6f627efb53457
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 6952
evaluation_seconds: 1.124
