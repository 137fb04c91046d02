base_score: 9357.1982642161747
base_std: 0.10365952969791277
removed: [theta, theta_dot, c1]
channels:
  - {channel: q_jt, importance: 0.99368289953009836, score: 59.11036155184204, diff_stderr: 0.00066872926315500328, dims: []}
  - {channel: q_jt_dot, importance: 0.99420489929315259, score: 54.225906275071075, diff_stderr: 0.00097319442576020068, dims: []}
  - {channel: theta, importance: 0, score: 9357.1982642161747, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9357.1982642161747, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.94129708762428521, score: 549.29478978647273, diff_stderr: 0.009965231112964313, dims: []}
  - {channel: c1, importance: 0, score: 9357.1982642161747, diff_stderr: 0, dims: []}
