base_score: 9358.670313939172
base_std: 0.1866798419098416
removed: [c1]
channels:
  - {channel: q_jt, importance: 0.99270005339713474, score: 68.317793565576864, diff_stderr: 0.0005978378338935518, dims: []}
  - {channel: q_jt_dot, importance: 0.99447860082052542, score: 51.672954592356817, diff_stderr: 0.00057524868297269141, dims: []}
  - {channel: c1_ddot, importance: 0.98536028826106248, score: 137.00823565582186, diff_stderr: 0.0020720326027503571, dims: []}
  - {channel: c_i, importance: 0.95848092107812932, score: 388.56337136820912, diff_stderr: 0.002481491298397131, dims: []}
  - {channel: c1, importance: 0, score: 9358.670313939172, diff_stderr: 0, dims: []}
