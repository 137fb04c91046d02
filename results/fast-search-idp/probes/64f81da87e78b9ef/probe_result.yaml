base_score: 9358.5892626608656
base_std: 0.18543186973644293
removed: [theta, theta_dot, prev_action]
channels:
  - {channel: q_jt, importance: 0.99299691750212848, score: 65.538972670109302, diff_stderr: 0.00075452770182897998, dims: []}
  - {channel: q_jt_dot, importance: 0.9937986191968472, score: 58.03617579805713, diff_stderr: 0.00061848800320389043, dims: []}
  - {channel: theta, importance: 0, score: 9358.5892626608656, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9358.5892626608656, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.99149554724444344, score: 79.589680242957996, diff_stderr: 0.0015972732252296001, dims: []}
  - {channel: prev_action, importance: 0.00065110296609917795, score: 9352.4958574334432, diff_stderr: 2.4639349799867646e-05, dims: []}
