base_score: 9358.5860022896377
base_std: 0.094743476373470248
removed: [c1]
channels:
  - {channel: q_jt, importance: 0.99180746919816498, score: 76.670504085378781, diff_stderr: 0.00063923387318362665, dims: []}
  - {channel: q_jt_dot, importance: 0.99219605269660083, score: 73.033911996196537, diff_stderr: 0.001216068856881376, dims: []}
  - {channel: c1_ddot, importance: 0.98573466384397768, score: 133.50337526770699, diff_stderr: 0.0020065933278062575, dims: []}
  - {channel: c1, importance: 0, score: 9358.5860022896377, diff_stderr: 0, dims: []}
