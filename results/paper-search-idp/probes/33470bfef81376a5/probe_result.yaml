base_score: 9359.3185195420883
base_std: 0.39834490956927776
removed: [c1]
channels:
  - {channel: q_jt, importance: 0.99239735834732878, score: 71.15554481728698, diff_stderr: 0.0010412876716028537, dims: []}
  - {channel: q_jt_dot, importance: 0.99340392881365047, score: 61.734731210618826, diff_stderr: 0.0010001898817142659, dims: []}
  - {channel: c1_ddot, importance: 0.98062061241372234, score: 181.37786113363239, diff_stderr: 0.0020142178316317986, dims: []}
  - {channel: c1_dot, importance: 0.9713204235613796, score: 268.4212908946032, diff_stderr: 0.0050829541937823389, dims: []}
  - {channel: c1, importance: 0, score: 9359.3185195420883, diff_stderr: 0, dims: []}
