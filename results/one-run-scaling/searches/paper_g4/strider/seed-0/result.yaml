search: paper_g4
task: strider
seed: 0
metric: all
grouping: custom
K: 5000
selected_groups: [height, previous_action, root_velocity]
selected_space: "sensor:enc_knee_f,c1_dot"
score: 34.289121853596328
