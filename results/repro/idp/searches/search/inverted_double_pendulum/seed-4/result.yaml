search: search
task: inverted_double_pendulum
seed: 4
metric: all
grouping: semantic
K: 30000
selected_groups: [C_1, cartesian]
selected_space: "q_jt,q_jt_dot,c1_ddot,c_i"
score: 1012.7650438246835
