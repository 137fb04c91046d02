search: fast2
task: inverted_double_pendulum
seed: 7
metric: all
grouping: semantic
K: 30000
selected_groups: [prev_action, C_1, cartesian]
selected_space: "q_jt,q_jt_dot,c1_ddot,c_i"
score: 799.57355117349721
race: "0.25:0.1,0.5:0.05"
candidate_steps: 187500
