search: paper
task: inverted_double_pendulum
seed: 0
metric: all
grouping: semantic
K: 30000
selected_groups: [cartesian, prev_action, C_1]
selected_space: "q_jt,q_jt_dot,c1_ddot,c_i"
score: 914.78347772281779
