search: saliency
task: hopper
seed: 1
metric: all
grouping: semantic
K: 100000
selected_groups: [C_1_dot, contact, prev_action]
selected_space: "rs,c1_dot,contact,prev_action"
score: 1
method: saliency
selector_trial: 09b51662df046a66
selector_steps: 100000
saliency_threshold: 0.25
saliency_samples: 4096
evaluation_steps: 0
