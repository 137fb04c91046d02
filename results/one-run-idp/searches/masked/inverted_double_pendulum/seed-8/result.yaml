search: masked
task: inverted_double_pendulum
seed: 8
metric: all
grouping: semantic
K: 30000
selected_groups: [C_1_dot, C_1, cartesian]
selected_space: "rs,c1_dot,c1,c_i"
score: 9357.8220924585785
method: masked
selector_trial: 1936fc2ec21e238e
selector_steps: 30000
mask_rate: 0.5
evaluation_steps: 52676
