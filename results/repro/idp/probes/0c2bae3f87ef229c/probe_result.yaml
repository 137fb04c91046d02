base_score: 9359.6391386845116
base_std: 0.14502357564732052
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99069778464671765, score: 87.065378897053833, diff_stderr: 0.00085868895436794429, dims: []}
  - {channel: q_jt_dot, importance: 0.99507806833946588, score: 46.067504207865696, diff_stderr: 0.00037444931919590268, dims: []}
  - {channel: theta, importance: 0, score: 9359.6391386845116, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.6391386845116, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.99030740315306465, score: 90.719208804066724, diff_stderr: 0.0017241734684722086, dims: []}
  - {channel: c_i, importance: 0.95042294698110408, score: 464.02332581629452, diff_stderr: 0.0081433738924137997, dims: []}
