search: masked
task: hopper
seed: 1
metric: all
grouping: semantic
K: 100000
selected_groups: [contact, prev_action, cartesian]
selected_space: "rs+c,prev_action,c_i"
score: 569.53659077561167
method: masked
selector_trial: a87c74f403163cd9
selector_steps: 100000
mask_rate: 0.5
evaluation_steps: 8831
