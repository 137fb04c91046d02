base_score: 9358.2313632801761
base_std: 0.15809524335538391
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99077910443132422, score: 86.291274108311953, diff_stderr: 0.00070255990169922945, dims: []}
  - {channel: q_jt_dot, importance: 0.99178972767914442, score: 76.833627934101315, diff_stderr: 0.00091941646948966854, dims: []}
  - {channel: theta, importance: 0, score: 9358.2313632801761, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9358.2313632801761, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.96907234897964001, score: 289.42811377131682, diff_stderr: 0.0057884644624303042, dims: []}
  - {channel: c1_dot, importance: 0.93866016723899848, score: 574.03234676236548, diff_stderr: 0.0098662844523687617, dims: []}
