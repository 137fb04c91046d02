train_steps: 5000
wall_seconds: 3.453
base_score: 87.612719894258632
base_std: 19.869838710530829
removed: []
channels:
  - {channel: sensor:enc_knee_f, importance: 0.57020514929958077, score: 37.65549586641054, diff_stderr: 0.11414300954878612, dims: []}
  - {channel: c1_dot, importance: 0.73482899627885057, score: 23.232352873100485, diff_stderr: 0.076582834870455405, dims: []}
