base_score: 9359.129540803322
base_std: 0.11030204699813628
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99467019308621107, score: 49.88235333362077, diff_stderr: 0.00030409048352920888, dims: []}
  - {channel: q_jt_dot, importance: 0.99279234920145021, score: 67.457337508502192, diff_stderr: 0.00047490104389589675, dims: []}
  - {channel: theta, importance: 0, score: 9359.129540803322, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.129540803322, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98483063745039667, score: 141.97202915314773, diff_stderr: 0.0018967774354427312, dims: []}
  - {channel: c_i, importance: 0.9148339959309244, score: 797.07966455506244, diff_stderr: 0.017415509803712578, dims: []}
