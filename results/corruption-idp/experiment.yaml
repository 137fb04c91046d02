# Issue 16's first measurement: InvertedDoublePendulum with RS as measured
# (clean) and as a typical robot would deliver it (@realistic: a 12-bit
# encoder on the cart and hinges, noisy differenced joint velocities, and a
# BMI088-class IMU's noise and offsets; docs/observations.md). Paper SAC
# settings, 3 seeds, 30k steps (IDP is solved by about 10k when clean).
name: corruption-idp
tasks: [inverted_double_pendulum]
spaces: [rs, "rs@realistic"]
# The symmetric critic, and a privileged one that sees the clean
# generalized state (gc: cart position, hinge angles and their velocities).
critic_spaces: [same, gc]
seeds: 3
steps: 30000
sac_preset: paper
eval_freq: 3000
eval_episodes: 5
test_episodes: 10
log_interval: 3000
checkpoint_freq: 10000
# Each trained policy under failing sensors (the report's robustness tables
# and sweeps): the default corruptions, on each channel and on all of them.
robustness: {episodes: 5}
