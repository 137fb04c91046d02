train_steps: 30000
wall_seconds: 24.681
base_score: 9357.8955747227865
base_std: 0.21446120110182693
removed: []
channels:
  - {channel: q_jt, importance: 0.99149324070110822, score: 79.605365198330375, diff_stderr: 0.00095702407022419311, dims: []}
  - {channel: q_jt_dot, importance: 0.99428038352580406, score: 53.523573692989807, diff_stderr: 0.00052320424070696563, dims: []}
  - {channel: c1_ddot, importance: 0.98932135062472704, score: 99.929685732882604, diff_stderr: 0.0012549658948210415, dims: []}
  - {channel: c_i, importance: 0.93892507620825949, score: 571.53275907726004, diff_stderr: 0.0060486736320223677, dims: []}
  - {channel: c1_dot, importance: 0.94267561655512566, score: 536.43559416250105, diff_stderr: 0.0042078129644314254, dims: []}
