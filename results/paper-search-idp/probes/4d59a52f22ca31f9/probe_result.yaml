base_score: 9358.8737509417115
base_std: 0.092952383571863251
removed: [prev_action]
channels:
  - {channel: q_jt, importance: 0.99319999863412423, score: 63.640354289462422, diff_stderr: 0.00083213042825139739, dims: []}
  - {channel: q_jt_dot, importance: 0.99330870802561433, score: 62.622956818965221, diff_stderr: 0.00066247398248904998, dims: []}
  - {channel: c1_ddot, importance: 0.98691172214531919, score: 122.49154005920298, diff_stderr: 0.001209840791762755, dims: []}
  - {channel: c1_dot, importance: 0.96633523801772447, score: 315.06425724761937, diff_stderr: 0.0043834931362483559, dims: []}
  - {channel: prev_action, importance: 7.1697289191506328e-05, score: 9358.2027450638834, diff_stderr: 3.4587694552793676e-06, dims: []}
