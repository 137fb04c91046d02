search: paper
task: inverted_double_pendulum
seed: 7
metric: all
grouping: semantic
K: 30000
selected_groups: [C_1, prev_action, cartesian]
selected_space: "q_jt,q_jt_dot,c1_ddot,c_i"
score: 913.8668526497114
