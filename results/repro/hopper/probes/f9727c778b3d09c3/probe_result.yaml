train_steps: 100000
wall_seconds: 780.105
base_score: 625.03206619187131
base_std: 8.5221481413502556
removed: []
channels:
  - {channel: q_jt, importance: 0.82360874038632947, score: 110.25019345451922, diff_stderr: 0.040953947309761915, dims: []}
  - {channel: q_jt_dot, importance: 0.60450903408656698, score: 247.19453558509198, diff_stderr: 0.051277465057493997, dims: []}
  - {channel: theta, importance: 0.31306793330840438, score: 429.35456897770035, diff_stderr: 0.072521688302475587, dims: []}
  - {channel: theta_dot, importance: 0.73954930060683888, score: 162.79003878282543, diff_stderr: 0.07750971161845932, dims: []}
  - {channel: c1_ddot, importance: 0.67996350735987632, score: 200.03307025165614, diff_stderr: 0.011739817169636003, dims: []}
  - {channel: c1_dot, importance: 0.45930474635674029, score: 337.95187156478454, diff_stderr: 0.12576362384806355, dims: []}
