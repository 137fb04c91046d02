base_score: 9339.1978832817294
base_std: 0.92929598217914544
removed: []
channels:
  - {channel: q_jt, importance: 0.99168626509748803, score: 77.643615403705937, diff_stderr: 0.0014761773961762261, dims: []}
  - {channel: q_jt_dot, importance: 0.9940623157056554, score: 55.453208593338346, diff_stderr: 0.00046808891979464244, dims: []}
  - {channel: c1_ddot, importance: 0.99407548017121317, score: 55.330263044467088, diff_stderr: 0.00044581142089173363, dims: []}
  - {channel: c1_dot, importance: 0.93526297837382533, score: 604.59185534113374, diff_stderr: 0.009778330365766582, dims: []}
