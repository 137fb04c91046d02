search: masked
task: inverted_double_pendulum
seed: 5
metric: all
grouping: semantic
K: 30000
selected_groups: [C_1_dot, C_1]
selected_space: "rs,c1_dot,c1"
score: 9359.505276315007
method: masked
selector_trial: 10e087a542cfb0d3
selector_steps: 30000
mask_rate: 0.5
evaluation_steps: 50000
