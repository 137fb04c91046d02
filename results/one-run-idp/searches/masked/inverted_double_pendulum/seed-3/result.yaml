search: masked
task: inverted_double_pendulum
seed: 3
metric: all
grouping: semantic
K: 30000
selected_groups: [cartesian, prev_action, C_1, C_1_dot]
selected_space: "rs+cp,prev_action,c1,c1_dot"
score: 9359.2565821604749
method: masked
selector_trial: 7cf37c1218ce3e05
selector_steps: 30000
mask_rate: 0.5
evaluation_steps: 50000
