search: search
task: inverted_double_pendulum
seed: 6
metric: all
grouping: semantic
K: 30000
selected_groups: [prev_action, cartesian, C_1]
selected_space: "q_jt,q_jt_dot,c1_ddot,c_i"
score: 891.18226492416204
