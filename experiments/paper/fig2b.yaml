# Figure 2b: malicious channels. Ours plus each candidate: root x, time t,
# frame counter, previous action, cumulative contacts, uniform noise; Hopper.
name: fig2b
tasks: [hopper]
spaces: [ours, "ours,x", "ours,t", "ours,frame", "ours,prev_action", "ours,contact_count", "ours,noise"]
seeds: 10
steps: 1000000
sac_preset: paper
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 50000
