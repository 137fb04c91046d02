train_steps: 100000
wall_seconds: 1360.617
base_score: 421.06241488927151
base_std: 1.7074699969402221
removed: [theta]
channels:
  - {channel: q_jt, importance: 0.98772717251228259, score: 5.1676263794977544, diff_stderr: 0.001459098760337206, dims: []}
  - {channel: theta, importance: -0.040204534602905531, score: 437.99103331867019, diff_stderr: 0.095109704346344984, dims: []}
  - {channel: theta_dot, importance: 0.7865187747652731, score: 89.888920230854595, diff_stderr: 0.041816203011057936, dims: []}
  - {channel: c_i, importance: 0.41969975524322634, score: 244.34262241812243, diff_stderr: 0.14969182140597179, dims: []}
  - {channel: c1_dot, importance: 0.81745217446973506, score: 76.864028250558746, diff_stderr: 0.044516324266394555, dims: []}
