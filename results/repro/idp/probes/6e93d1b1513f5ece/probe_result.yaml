base_score: 9359.7431100824979
base_std: 0.15970442656929629
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99097581111031041, score: 84.464089784354456, diff_stderr: 0.0011826256719331865, dims: []}
  - {channel: q_jt_dot, importance: 0.99417717984977527, score: 54.500100782315918, diff_stderr: 0.00044810975023073222, dims: []}
  - {channel: theta, importance: 0, score: 9359.7431100824979, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.7431100824979, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98444900163472493, score: 145.55334980428802, diff_stderr: 0.0030125892695006757, dims: []}
  - {channel: c_i, importance: 0.92540919624321083, score: 698.15076153812424, diff_stderr: 0.009603064765563574, dims: []}
