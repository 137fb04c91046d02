train_steps: 30000
wall_seconds: 27.036
base_score: 9357.8201860363224
base_std: 0.15741585337701203
removed: [prev_action]
channels:
  - {channel: q_jt, importance: 0.99159034502187882, score: 78.696039111862277, diff_stderr: 0.00095317065263375415, dims: []}
  - {channel: q_jt_dot, importance: 0.99358562666325301, score: 60.024552291384033, diff_stderr: 0.00083968757804404252, dims: []}
  - {channel: c1_ddot, importance: 0.98940793866117327, score: 99.118605408207287, diff_stderr: 0.001272933564532254, dims: []}
  - {channel: prev_action, importance: 8.0541571418022871e-05, score: 9357.0664924934918, diff_stderr: 2.560692159071977e-06, dims: []}
