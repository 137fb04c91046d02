base_score: 9359.3079739298937
base_std: 0.093532444101518411
removed: [c1]
channels:
  - {channel: q_jt, importance: 0.99098200868804298, score: 84.402157994829153, diff_stderr: 0.00093913086257326492, dims: []}
  - {channel: q_jt_dot, importance: 0.99388501314211908, score: 57.232045259441669, diff_stderr: 0.00082422920723947493, dims: []}
  - {channel: c1_ddot, importance: 0.98749980814075278, score: 116.99314534390528, diff_stderr: 0.0017856759206038755, dims: []}
  - {channel: c_i, importance: 0.91278364044561866, score: 816.28476943445844, diff_stderr: 0.017011830923827635, dims: []}
  - {channel: c1, importance: 0, score: 9359.3079739298937, diff_stderr: 0, dims: []}
