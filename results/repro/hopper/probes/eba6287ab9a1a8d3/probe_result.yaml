train_steps: 100000
wall_seconds: 1524.225
base_score: 1378.1012991160264
base_std: 66.095431600574614
removed: [c1]
channels:
  - {channel: q_jt, importance: 0.99712106144750545, score: 3.9674689592680736, diff_stderr: 0.015993755789834956, dims: []}
  - {channel: q_jt_dot, importance: 0.9825920611231902, score: 23.989903181064022, diff_stderr: 0.014444221120234288, dims: []}
  - {channel: theta, importance: 0.66882982616120035, score: 456.38604679573007, diff_stderr: 0.097825462442425029, dims: []}
  - {channel: theta_dot, importance: 0.8796118159226709, score: 165.90711287518667, diff_stderr: 0.030983386760643664, dims: []}
  - {channel: c1_ddot, importance: 0.9928899544071903, score: 9.7983630682252425, diff_stderr: 0.016347475838440501, dims: []}
  - {channel: c1_dot, importance: 0.96307688996098961, score: 50.883785912164221, diff_stderr: 0.01415701463737507, dims: []}
  - {channel: c1, importance: -0.25858130073368774, score: 1734.4525255842334, diff_stderr: 0.20049006756230961, dims: []}
