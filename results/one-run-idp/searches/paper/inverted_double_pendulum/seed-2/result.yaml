search: paper
task: inverted_double_pendulum
seed: 2
metric: all
grouping: semantic
K: 30000
selected_groups: [cartesian, C_1_dot, C_1]
selected_space: "q_jt,q_jt_dot,c1_ddot,c_i,c1_dot"
score: 926.4164185392242
