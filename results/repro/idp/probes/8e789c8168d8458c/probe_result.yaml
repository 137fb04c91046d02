base_score: 9357.1721356297094
base_std: 0.26184648612418038
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99328600449287874, score: 62.824011677978731, diff_stderr: 0.00083584094370675436, dims: []}
  - {channel: q_jt_dot, importance: 0.99477606519747031, score: 48.881257172577342, diff_stderr: 0.00039623525843330838, dims: []}
  - {channel: theta, importance: 0, score: 9357.1721356297094, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9357.1721356297094, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98054827564416125, score: 182.01313313240439, diff_stderr: 0.0029654069569186549, dims: []}
  - {channel: c1_dot, importance: 0.9353152265028718, score: 605.26656016684626, diff_stderr: 0.0076079935783489108, dims: []}
