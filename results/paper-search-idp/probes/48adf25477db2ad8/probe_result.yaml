base_score: 9359.4176630243383
base_std: 0.12060652943408284
removed: [theta, theta_dot, prev_action]
channels:
  - {channel: q_jt, importance: 0.99229768740433932, score: 72.08916055396152, diff_stderr: 0.00075178995757983627, dims: []}
  - {channel: q_jt_dot, importance: 0.99427281531580225, score: 53.603113492683271, diff_stderr: 0.00037620115345431821, dims: []}
  - {channel: theta, importance: 0, score: 9359.4176630243383, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.4176630243383, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.99130317447882543, score: 81.397222395121432, diff_stderr: 0.0012570740417939437, dims: []}
  - {channel: prev_action, importance: 0.0002267841280534689, score: 9357.295095650541, diff_stderr: 4.6990212940205623e-06, dims: []}
