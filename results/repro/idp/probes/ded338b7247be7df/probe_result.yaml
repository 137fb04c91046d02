base_score: 9359.571229765199
base_std: 0.10787511050124332
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99067839521136447, score: 87.246223994954889, diff_stderr: 0.0010324191268688931, dims: []}
  - {channel: q_jt_dot, importance: 0.99348902909468817, score: 60.939895963193941, diff_stderr: 0.00089476446230905729, dims: []}
  - {channel: theta, importance: 0, score: 9359.571229765199, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.571229765199, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98069646814351963, score: 180.67278139677072, diff_stderr: 0.0020609287413912956, dims: []}
  - {channel: c_i, importance: 0.92714738024617216, score: 681.86928386095155, diff_stderr: 0.010229499388927974, dims: []}
