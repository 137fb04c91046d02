# Figure 1 of the paper: learning curves of seven observation spaces on the
# four tasks, 10 seeds, SAC with lr 3e-3 and [256,256] ([64,64] for IDP).
# Full size is 1e6 steps (IDP: 1e5); use `obspace run ... --scale 0.05` for a look.
name: fig1
tasks: [hopper, walker2d, half_cheetah, inverted_double_pendulum]
spaces: [rs, gc, mc, oai, rs+c, rs+cp, ours]
seeds: 10
steps: {inverted_double_pendulum: 100000, default: 1000000}
sac_preset: paper
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 50000
