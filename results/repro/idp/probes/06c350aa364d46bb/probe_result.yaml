base_score: 9359.3283745982826
base_std: 0.20044509674222291
removed: []
channels:
  - {channel: q_jt, importance: 0.99078412525945636, score: 86.254397955914314, diff_stderr: 0.00075016385063470198, dims: []}
  - {channel: q_jt_dot, importance: 0.99329655455556731, score: 62.739747155649937, diff_stderr: 0.00079619997849242059, dims: []}
  - {channel: c1_ddot, importance: 0.99201397542810776, score: 74.743826375949567, diff_stderr: 0.0011113601041769347, dims: []}
  - {channel: c_i, importance: 0.89156891677951411, score: 1014.842113873921, diff_stderr: 0.015556035435663598, dims: []}
