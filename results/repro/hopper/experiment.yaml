# Reproduction, item 2 (docs/reproduction.md): Hopper, the spaces of claims
# C1, C3 and C5 (RS, OAI, Ours, Ours+x, RS+C), lr 3e-3, [256,256].
# Differs from the paper: 3 seeds instead of 10, 200k steps instead of 1M,
# Gymnasium's Hopper-v4 (MuJoCo 2.2.2) instead of Gym -v2.
# Item 4 (Table 3, Figure 4) joins the same store: Algorithm 1 from RS with
# K = 100k (paper: 200k), 3 seeds, then each seed's selected space for 200k
# steps beside RS and OAI (the grid's trial ids are unchanged by adding them).
# The search `fast` is issue 17's fast mode with the same seeds and settings,
# so each seed's decisions compare one to one (docs/search.md), under the
# rule that was the default until 2026-12-18 (0.25:0.1,0.5:0); `fast2` under
# the default since (0.25:0.1,0.5:0.05), chosen from these records and
# IDP's (docs/search.md, "The trade-off"); its candidates that the race does
# not stop take the paper's record (one run, many ids); candidates
# and probes of equal config (the start space, Algorithm 2 policies) are
# shared by the two searches through the store.
# Rerun: build/obspace run experiments/repro/hopper.yaml --out results/repro/hopper
# sac.gemm: openblas: the kernel that trained the committed results (the
# default became onednn on 2026-12-19; docs/performance.md).
name: repro-hopper
tasks: [hopper]
searches:
  paper: {steps: 100000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05}
  fast: {steps: 100000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05, race: "0.25:0.1,0.5:0"}
  fast2: {steps: 100000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05, race: "0.25:0.1,0.5:0.05"}
# Item 5, Figure 2a (C4): RS, OAI and Ours with a history of N = 2 ("@h2"),
# beside the no-history runs above (added after items 2 and 4 finished).
# Then C5's other probes (Figure 2b): Ours plus t, the frame counter, the
# previous action, the cumulative contact count or a noise channel, which
# the paper finds do not slow Hopper (added after Figure 2a was queued).
# Then GC, MC and RS+CP (C2 and C3 on locomotion; issue 31, item 3).
spaces: [rs, oai, ours, ours+x, rs+c, "search:paper", "search:fast", "rs@h2", "oai@h2", "ours@h2",
         "ours,t", "ours,frame", "ours,prev_action", "ours,contact_count", "ours,noise", gc, mc, rs+cp]
seeds: 3
steps: 200000
sac_preset: paper
set: {sac.gemm: openblas}
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
# The report's panels beside the all-spaces figure: Figure 1's spaces,
# Figure 2b's Ours against Ours+x, and Figure 4 (each seed's searched space
# against RS and OAI).
figures:
  - {title: "Figure 1 spaces", spaces: [rs, gc, mc, oai, rs+c, rs+cp, ours]}
  - {title: "Figure 2b Ours and Ours+x", spaces: [ours, ours+x]}
  - {title: "Figure 4 searched space", spaces: [rs, oai, "search:paper"]}
  - {title: "Figure 2a history", spaces: [rs, "rs@h2", oai, "oai@h2", ours, "ours@h2"]}
  - {title: "Figure 2b probes", spaces: [ours, ours+x, "ours,t", "ours,frame", "ours,prev_action", "ours,contact_count", "ours,noise"]}
