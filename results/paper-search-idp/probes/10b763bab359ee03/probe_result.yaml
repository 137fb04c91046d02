base_score: 9354.2085859144408
base_std: 0.10514238934868518
removed: [prev_action]
channels:
  - {channel: q_jt, importance: 0.99071147416506955, score: 86.886808115595088, diff_stderr: 0.0015538190380098079, dims: []}
  - {channel: q_jt_dot, importance: 0.99338306378659869, score: 61.896201539846082, diff_stderr: 0.00089122392577133016, dims: []}
  - {channel: c1_ddot, importance: 0.98802094388316808, score: 112.05458957922005, diff_stderr: 0.0014184642382770625, dims: []}
  - {channel: c_i, importance: 0.96168251600783394, score: 358.42973775015952, diff_stderr: 0.0019241053027559921, dims: []}
  - {channel: prev_action, importance: 0.00018518080309879928, score: 9352.4763660561475, diff_stderr: 6.201027140686622e-06, dims: []}
