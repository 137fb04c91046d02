train_steps: 5000
wall_seconds: 3.756
base_score: 60.609752751878787
base_std: 7.7040182386782705
removed: []
channels:
  - {channel: r_i, importance: 0.67233667154167853, score: 19.85959332371651, diff_stderr: 0.042808084362201897, dims: []}
  - {channel: c_i_dot, importance: 0.16786792474796933, score: 50.435319337933372, diff_stderr: 0.16800693241497242, dims: []}
