search: fast2
task: hopper
seed: 0
metric: all
grouping: semantic
K: 100000
selected_groups: [C_1_dot, contact, C_1, cartesian]
selected_space: "rs,c1_dot,c_i"
score: 673.02174185064507
race: "0.25:0.1,0.5:0.05"
candidate_steps: 550000
