search: fast2
task: hopper
seed: 2
metric: all
grouping: semantic
K: 100000
selected_groups: [cartesian, C_1_dot]
selected_space: "rs,c1_dot"
score: 645.73688093467024
race: "0.25:0.1,0.5:0.05"
candidate_steps: 450000
