train_steps: 30000
wall_seconds: 28.611
base_score: 9357.686619383483
base_std: 0.085176182579871348
removed: [prev_action]
channels:
  - {channel: q_jt, importance: 0.99118050635029531, score: 82.530057715579318, diff_stderr: 0.001026329994209768, dims: []}
  - {channel: q_jt_dot, importance: 0.99269182939054035, score: 68.387570324312463, diff_stderr: 0.0008720083324202432, dims: []}
  - {channel: c1_ddot, importance: 0.97524774209149534, score: 231.6238726299442, diff_stderr: 0.0026351130309060235, dims: []}
  - {channel: c_i, importance: 0.88849680168269829, score: 1043.4119869122767, diff_stderr: 0.019880859025763996, dims: []}
  - {channel: prev_action, importance: 0.00010910975360492544, score: 9356.66560450213, diff_stderr: 2.8289222688310656e-06, dims: []}
