# Figure 5 of the paper: the search's design choices on Hopper. Every variant
# runs Algorithm 1 per seed; the report draws the full-length curves of the
# spaces they selected, one panel per design choice:
#   (a) score metric All / Test / Half       (b) K = 50k / 100k / 200k
#   (c) semantic vs random grouping           (d) dropout in the test on / off
# "all" is the shared reference (metric All, K 200k, semantic, dropout 0.1).
# Full size is large (9 searches x 10 seeds); try --scale 0.05 first.
name: fig5
tasks: [hopper]
searches:
  all:       {steps: 200000, metric: all}
  test:      {steps: 200000, metric: test}
  half:      {steps: 200000, metric: half}
  k50k:      {steps: 50000, metric: all}
  k100k:     {steps: 100000, metric: all}
  random:    {steps: 200000, metric: all, grouping: random}
  nodropout: {steps: 200000, metric: all, dropout: 0.0}
spaces: ["search:all", "search:test", "search:half", "search:k50k", "search:k100k", "search:random",
         "search:nodropout"]
figures:
  - {title: "(a) evaluation metric", spaces: ["search:all", "search:test", "search:half"]}
  - {title: "(b) training time K", spaces: ["search:k50k", "search:k100k", "search:all"]}
  - {title: "(c) grouping", spaces: ["search:all", "search:random"]}
  - {title: "(d) dropout in the test", spaces: ["search:all", "search:nodropout"]}
seeds: 10
steps: 1000000
sac_preset: paper
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 50000
