search: masked
task: hopper
seed: 0
metric: all
grouping: semantic
K: 100000
selected_groups: [contact, C_1_dot, C_1]
selected_space: "rs+c,c1_dot,c1"
score: 1224.8420426240282
method: masked
selector_trial: b3077ead9e7bf5ba
selector_steps: 100000
mask_rate: 0.5
evaluation_steps: 14120
