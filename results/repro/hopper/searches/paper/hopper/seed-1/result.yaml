search: paper
task: hopper
seed: 1
metric: all
grouping: semantic
K: 100000
selected_groups: [cartesian, C_1_dot, contact]
selected_space: "q_jt,theta_dot,c_i,c1_dot,contact"
score: 577.10934801296492
