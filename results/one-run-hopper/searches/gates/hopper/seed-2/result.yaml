search: gates
task: hopper
seed: 2
metric: all
grouping: semantic
K: 100000
selected_groups: [C_1_dot, cartesian, contact, prev_action]
selected_space: "rs,c1_dot,c_i,contact,prev_action"
score: 1
method: gates
selector_trial: 20d12534676c6e2a
selector_steps: 100000
gate_penalty: 0.10000000000000001
gate_threshold: 0.10000000000000001
evaluation_steps: 0
