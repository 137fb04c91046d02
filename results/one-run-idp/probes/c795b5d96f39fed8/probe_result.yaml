train_steps: 30000
wall_seconds: 23.648
base_score: 9357.733275605211
base_std: 0.078979963697150948
removed: []
channels:
  - {channel: q_jt, importance: 0.9938825197607063, score: 57.245748398095316, diff_stderr: 0.00039199158755350288, dims: []}
  - {channel: q_jt_dot, importance: 0.99288336653529252, score: 66.595557782979171, diff_stderr: 0.00068034624108860066, dims: []}
  - {channel: c1_ddot, importance: 0.96294965475468697, score: 346.70724857472618, diff_stderr: 0.0056482030733803965, dims: []}
  - {channel: c_i, importance: 0.89187082277982077, score: 1011.8439997370845, diff_stderr: 0.011709214252913977, dims: []}
