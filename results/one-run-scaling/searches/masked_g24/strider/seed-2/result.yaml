search: masked_g24
task: strider
seed: 2
metric: all
grouping: custom
K: 5000
selected_groups: [vel_knee_f, root_position, height, orientation, contact, vel_knee_b]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:vel_knee_f,c1,z,theta,contact,sensor:vel_knee_b"
score: 188.27349116432285
method: masked
selector_trial: e5beb2029753c280
selector_steps: 5000
mask_rate: 0.5
mask_margin: 0
evaluation_steps: 17657
evaluation_seconds: 18.419
