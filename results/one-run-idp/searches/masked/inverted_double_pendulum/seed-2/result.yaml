search: masked
task: inverted_double_pendulum
seed: 2
metric: all
grouping: semantic
K: 30000
selected_groups: [cartesian, C_1_dot, prev_action, C_1]
selected_space: "rs+cp,c1_dot,prev_action,c1"
score: 9359.7854328576759
method: masked
selector_trial: 60fc1a4534064adc
selector_steps: 30000
mask_rate: 0.5
evaluation_steps: 60000
