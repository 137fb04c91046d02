base_score: 9357.8014922768834
base_std: 0.15352390521199147
removed: [theta, theta_dot, prev_action]
channels:
  - {channel: q_jt, importance: 0.99288767740915429, score: 66.55570295417057, diff_stderr: 0.00090329679734482498, dims: []}
  - {channel: q_jt_dot, importance: 0.99348259744622169, score: 60.988559343515227, diff_stderr: 0.00039184657998523519, dims: []}
  - {channel: theta, importance: 0, score: 9357.8014922768834, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9357.8014922768834, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.9870306764341662, score: 121.3643554181823, diff_stderr: 0.00099598553583372549, dims: []}
  - {channel: prev_action, importance: 0.00016104040778011259, score: 9356.2945081086418, diff_stderr: 1.4003930342878704e-05, dims: []}
