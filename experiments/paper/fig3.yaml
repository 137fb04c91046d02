# Figure 3 of the paper: the Dropout-Permutation test on Hopper with the
# "Ours+x" space (Ours plus the malicious probe channels), importance per
# dimension by dropout rate. Each rate trains its own dropout policy.
# A quick look: `obspace run experiments/paper/fig3.yaml --scale 0.05`.
name: fig3
tasks: [hopper]
probes:
  - {task: hopper, space: ours+x, dropout: [0.3, 0.1, 0.05, 0.01], steps: 200000, episodes: 10, threshold: 0.05}
sac_preset: paper
