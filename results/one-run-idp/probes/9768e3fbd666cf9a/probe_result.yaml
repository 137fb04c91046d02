train_steps: 30000
wall_seconds: 34.456
base_score: 9355.9834543509969
base_std: 0.38902289059354483
removed: [theta, theta_dot, c1]
channels:
  - {channel: q_jt, importance: 0.99468446902678631, score: 49.732019836477136, diff_stderr: 0.00045334914990437589, dims: []}
  - {channel: q_jt_dot, importance: 0.99348145347876105, score: 60.987413399128442, diff_stderr: 0.00052748442621544352, dims: []}
  - {channel: theta, importance: 0, score: 9355.9834543509969, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9355.9834543509969, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.99289548734748778, score: 66.469702828131659, diff_stderr: 0.0010266514584503423, dims: []}
  - {channel: c1, importance: 0, score: 9355.9834543509969, diff_stderr: 0, dims: []}
