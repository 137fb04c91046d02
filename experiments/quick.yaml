# A small benchmark grid (the README's main job is a search: scripts/setup.sh)
# that runs in a few minutes on 2 cores. InvertedDoublePendulum, four observation spaces, 3 seeds, 10000 steps.
name: quick
tasks: [inverted_double_pendulum]
spaces: [rs, gc, oai, ours]
seeds: 3
steps: 10000
sac_preset: paper
eval_freq: 1000
eval_episodes: 5
test_episodes: 5
log_interval: 1000
checkpoint_freq: 5000
