search: fast2
task: inverted_double_pendulum
seed: 1
metric: all
grouping: semantic
K: 30000
selected_groups: [cartesian, C_1_dot]
selected_space: "q_jt,q_jt_dot,c1_ddot,c_i,c1_dot"
score: 1004.5015735839413
race: "0.25:0.1,0.5:0.05"
candidate_steps: 112500
