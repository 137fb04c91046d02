# Figure 2a: short history. RS, OAI and Ours with and without 2-step history
# (o_t, o_{t-1}, a_{t-1}) on Hopper, 10 seeds.
name: fig2a
tasks: [hopper]
spaces: [rs, "rs@h2", oai, "oai@h2", ours, "ours@h2"]
seeds: 10
steps: 1000000
sac_preset: paper
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 50000
