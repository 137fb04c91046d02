base_score: 371.52962158374356
base_std: 1.4369087626809922
removed: [c_i]
channels:
  - {channel: q_jt, importance: 0.98552874238852295, score: 5.3765008642329137, diff_stderr: 0.0015723541946527063, dims: []}
  - {channel: q_jt_dot, importance: 0.58214855095249873, score: 155.24419074283705, diff_stderr: 0.054029152984216289, dims: []}
  - {channel: theta, importance: 0.31659339979047429, score: 253.9057955636778, diff_stderr: 0.094926282963565353, dims: []}
  - {channel: theta_dot, importance: 0.61317147069137778, score: 143.71825711182845, diff_stderr: 0.045155481900195346, dims: []}
  - {channel: c1_ddot, importance: 0.77296667466323066, score: 84.349605449268807, diff_stderr: 0.061849029833371261, dims: []}
  - {channel: c_i, importance: 0.014171604099635127, score: 366.26445087537149, diff_stderr: 0.03660858093281328, dims: []}
