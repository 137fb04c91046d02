base_score: 9358.9890116351562
base_std: 0.23289563894804022
removed: []
channels:
  - {channel: q_jt, importance: 0.99277593796806074, score: 67.609917176290367, diff_stderr: 0.00088447281668599961, dims: []}
  - {channel: q_jt_dot, importance: 0.99348263914039026, score: 60.995908669948811, diff_stderr: 0.00069884721147149217, dims: []}
  - {channel: c1_ddot, importance: 0.98569522276540755, score: 133.87825295243928, diff_stderr: 0.0022487182889461403, dims: []}
  - {channel: c_i, importance: 0.94879750404773588, score: 479.20359698553273, diff_stderr: 0.0047459546225297579, dims: []}
