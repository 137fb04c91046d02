search: masked_g16
task: strider
seed: 0
metric: all
grouping: custom
K: 5000
selected_groups: [orientation, touch_f]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,theta,sensor:touch_f"
score: 44.871883508985547
method: masked
selector_trial: 76e38b46a80336a3
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 3432
evaluation_seconds: 0.891
