base_score: 9359.6474653649875
base_std: 0.10445291048395483
removed: [theta, theta_dot, c1]
channels:
  - {channel: q_jt, importance: 0.99189545335448104, score: 75.85569946866346, diff_stderr: 0.00092690326590291066, dims: []}
  - {channel: q_jt_dot, importance: 0.99141697497373615, score: 80.334088432235291, diff_stderr: 0.00078519895404759112, dims: []}
  - {channel: theta, importance: 0, score: 9359.6474653649875, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.6474653649875, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98791903387613134, score: 113.07358396042699, diff_stderr: 0.002234483465461332, dims: []}
  - {channel: c1, importance: 0, score: 9359.6474653649875, diff_stderr: 0, dims: []}
