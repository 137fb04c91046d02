train_steps: 30000
wall_seconds: 49.669
base_score: 9355.3505273961528
base_std: 0.11974394223500034
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99047964236529629, score: 89.066282818824462, diff_stderr: 0.00099292584173706717, dims: []}
  - {channel: q_jt_dot, importance: 0.99476398528982246, score: 48.984752980313701, diff_stderr: 0.00061542538355179553, dims: []}
  - {channel: theta, importance: 0, score: 9355.3505273961528, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9355.3505273961528, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98840518596936433, score: 108.47354955656729, diff_stderr: 0.001399925297708575, dims: []}
  - {channel: c_i, importance: 0.91160206904590635, score: 826.99362997210847, diff_stderr: 0.025808626135178061, dims: []}
