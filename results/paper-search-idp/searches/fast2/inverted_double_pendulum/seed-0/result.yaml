search: fast2
task: inverted_double_pendulum
seed: 0
metric: all
grouping: semantic
K: 30000
selected_groups: [cartesian, prev_action]
selected_space: "q_jt,q_jt_dot,c1_ddot,c_i"
score: 860.32857005873586
race: "0.25:0.1,0.5:0.05"
candidate_steps: 112500
