base_score: 9355.880636155307
base_std: 2.351077647316747
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99257977613865833, score: 69.422728740265399, diff_stderr: 0.00081587094328759886, dims: []}
  - {channel: q_jt_dot, importance: 0.99179458041091451, score: 76.768926245055368, diff_stderr: 0.00092841098841003747, dims: []}
  - {channel: theta, importance: 0, score: 9355.880636155307, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9355.880636155307, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.99098610857719516, score: 84.332892219026988, diff_stderr: 0.0006455508458176086, dims: []}
  - {channel: c_i, importance: 0.94171376749700442, score: 545.31903402922285, diff_stderr: 0.0060123936588296492, dims: []}
