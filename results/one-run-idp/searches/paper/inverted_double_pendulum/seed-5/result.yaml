search: paper
task: inverted_double_pendulum
seed: 5
metric: all
grouping: semantic
K: 30000
selected_groups: [prev_action, C_1_dot]
selected_space: "q_jt,q_jt_dot,c1_ddot,c1_dot"
score: 937.97175210374621
