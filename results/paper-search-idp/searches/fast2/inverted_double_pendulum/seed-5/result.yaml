search: fast2
task: inverted_double_pendulum
seed: 5
metric: all
grouping: semantic
K: 30000
selected_groups: [C_1_dot, C_1, prev_action]
selected_space: "q_jt,q_jt_dot,c1_ddot,c1_dot"
score: 876.42553299913311
race: "0.25:0.1,0.5:0.05"
candidate_steps: 127500
