search: masked_g16
task: strider
seed: 3
metric: all
grouping: custom
K: 5000
selected_groups: [touch_f, previous_action]
selected_space: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b,sensor:touch_f,prev_action"
score: 66.335301786374117
method: masked
selector_trial: f4a7f1a2ffa02f28
selector_steps: 5000
mask_rate: 0.5
evaluation_steps: 5767
evaluation_seconds: 0.976
