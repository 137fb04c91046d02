search: fast2
task: hopper
seed: 1
metric: all
grouping: semantic
K: 100000
selected_groups: [cartesian, C_1_dot, contact]
selected_space: "q_jt,theta_dot,c_i,c1_dot,contact"
score: 577.10934801296492
race: "0.25:0.1,0.5:0.05"
candidate_steps: 700000
