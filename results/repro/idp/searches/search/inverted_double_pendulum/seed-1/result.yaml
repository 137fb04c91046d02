search: search
task: inverted_double_pendulum
seed: 1
metric: all
grouping: semantic
K: 30000
selected_groups: [cartesian, C_1]
selected_space: "q_jt,q_jt_dot,c1_ddot,c_i"
score: 915.18598845256395
