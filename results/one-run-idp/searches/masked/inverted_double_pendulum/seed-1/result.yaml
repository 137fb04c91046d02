search: masked
task: inverted_double_pendulum
seed: 1
metric: all
grouping: semantic
K: 30000
selected_groups: [C_1_dot, cartesian]
selected_space: "rs,c1_dot,c_i"
score: 8494.7373900150633
method: masked
selector_trial: 95bd26f1928c116f
selector_steps: 30000
mask_rate: 0.5
evaluation_steps: 46322
