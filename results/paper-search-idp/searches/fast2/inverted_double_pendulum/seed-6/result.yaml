search: fast2
task: inverted_double_pendulum
seed: 6
metric: all
grouping: semantic
K: 30000
selected_groups: [prev_action, C_1_dot]
selected_space: "q_jt,q_jt_dot,c1_ddot,c1_dot"
score: 841.85253783126029
race: "0.25:0.1,0.5:0.05"
candidate_steps: 165000
