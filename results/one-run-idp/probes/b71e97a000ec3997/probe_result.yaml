train_steps: 30000
wall_seconds: 25.331
base_score: 9355.3656842791497
base_std: 0.10680723887981344
removed: [c1]
channels:
  - {channel: q_jt, importance: 0.99178694309449145, score: 76.836150736825559, diff_stderr: 0.00071291260978678303, dims: []}
  - {channel: q_jt_dot, importance: 0.99160007641862125, score: 78.584356823798458, diff_stderr: 0.0012086212028721835, dims: []}
  - {channel: c1_ddot, importance: 0.9835069929809972, score: 154.29811189615398, diff_stderr: 0.0022890087628416249, dims: []}
  - {channel: c_i, importance: 0.93348452203182686, score: 622.27662005687228, diff_stderr: 0.015410510716825677, dims: []}
  - {channel: c1_dot, importance: 0.96198636103640911, score: 355.63149349455534, diff_stderr: 0.0042616301833121291, dims: []}
  - {channel: c1, importance: 0, score: 9355.3656842791497, diff_stderr: 0, dims: []}
