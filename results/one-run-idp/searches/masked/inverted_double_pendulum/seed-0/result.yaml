search: masked
task: inverted_double_pendulum
seed: 0
metric: all
grouping: semantic
K: 30000
selected_groups: [prev_action, C_1_dot]
selected_space: "rs,prev_action,c1_dot"
score: 9354.9593587584768
method: masked
selector_trial: 76ef18627dae2236
selector_steps: 30000
mask_rate: 0.5
evaluation_steps: 43159
