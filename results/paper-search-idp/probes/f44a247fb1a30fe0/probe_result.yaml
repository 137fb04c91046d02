base_score: 1874.9062559019026
base_std: 315.88660614178957
removed: []
channels:
  - {channel: q_jt, importance: 0.95858500252083567, score: 77.649237861846728, diff_stderr: 0.054627950708461791, dims: []}
  - {channel: q_jt_dot, importance: 0.97148961649927368, score: 53.45429638367407, diff_stderr: 0.056263562852665032, dims: []}
  - {channel: c1_ddot, importance: 0.96053513683152358, score: 73.992918842888969, diff_stderr: 0.057409308487132153, dims: []}
  - {channel: c_i, importance: 0.59599071424494832, score: 757.47953730460597, diff_stderr: 0.069389071507417535, dims: []}
