train_steps: 100000
wall_seconds: 614.739
base_score: 801.2575633255808
base_std: 15.255029322715028
removed: []
channels:
  - {channel: q_jt, importance: 0.99919700726970961, score: 0.64340399844057705, diff_stderr: 0.0062753293395453914, dims: []}
  - {channel: theta_dot, importance: 0.8884072404346447, score: 89.414542614114026, diff_stderr: 0.019876208530929963, dims: []}
  - {channel: c_i, importance: 0.98288738938504983, score: 13.711608683474376, diff_stderr: 0.0074176296714004381, dims: []}
  - {channel: c1_dot, importance: 0.75520070023679198, score: 196.14729043207655, diff_stderr: 0.1045334572399431, dims: []}
  - {channel: contact, importance: 0.29607111521875074, score: 564.0283429743173, diff_stderr: 0.069458643270090964, dims: []}
