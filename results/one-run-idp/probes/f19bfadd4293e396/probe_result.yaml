train_steps: 30000
wall_seconds: 25.042
base_score: 9357.8958913484385
base_std: 0.081385913860723427
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99279287769104974, score: 67.44350024337146, diff_stderr: 0.00074224130988651785, dims: []}
  - {channel: q_jt_dot, importance: 0.99398033584043421, score: 56.331390506098309, diff_stderr: 0.00073782755292224687, dims: []}
  - {channel: theta, importance: 0, score: 9357.8958913484385, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9357.8958913484385, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98833911416936271, score: 109.12135560400445, diff_stderr: 0.001354347722375992, dims: []}
  - {channel: c_i, importance: 0.90341314758090197, score: 903.84970941095548, diff_stderr: 0.014410511111794467, dims: []}
