search: masked
task: inverted_double_pendulum
seed: 4
metric: all
grouping: semantic
K: 30000
selected_groups: [cartesian, prev_action]
selected_space: "rs+cp,prev_action"
score: 9359.7755711109749
method: masked
selector_trial: 1710a7767ff0b06a
selector_steps: 30000
mask_rate: 0.5
evaluation_steps: 60282
