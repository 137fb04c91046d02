train_steps: 200000
wall_seconds: 1372.009
base_score: 903.2765784193482
base_std: 119.13434206810702
removed: [x]
channels:
  - {channel: q_jt, importance: 0.61458612086824671, score: 348.13533001745839, diff_stderr: 0.069938773496857176, dims: [{label: "q_jt[thigh_joint]", importance: 0.81541582114515809}, {label: "q_jt[leg_joint]", importance: 0.64729798771112224}, {label: "q_jt[foot_joint]", importance: 0.32936598246480259}]}
  - {channel: q_jt_dot, importance: 0.94412771235049264, score: 50.468128816508596, diff_stderr: 0.048290994752788315, dims: [{label: "q_jt_dot[thigh_joint]", importance: 0.84904275765388337}, {label: "q_jt_dot[leg_joint]", importance: 0.80630347593869589}, {label: "q_jt_dot[foot_joint]", importance: 0.8657637481940027}]}
  - {channel: theta, importance: 0.53353527814436164, score: 421.34665791109393, diff_stderr: 0.099947155202281646, dims: [{label: theta.roll, importance: 0}, {label: theta.pitch, importance: 0.58530052595408166}, {label: theta.yaw, importance: 0}]}
  - {channel: theta_dot, importance: 0.84618345560862185, score: 138.9388819221318, diff_stderr: 0.051238191253105178, dims: [{label: theta_dot.x, importance: 0}, {label: theta_dot.y, importance: 0.88281387576989034}, {label: theta_dot.z, importance: 0}]}
  - {channel: c1_ddot, importance: 0.80358591486192144, score: 177.41624277689019, diff_stderr: 0.032880320129779136, dims: [{label: C_1_ddot.x, importance: 0.65035727149453659}, {label: C_1_ddot.y, importance: 0}, {label: C_1_ddot.z, importance: 0.64755075004240059}]}
  - {channel: z, importance: 0.58937298952045403, score: 370.90976103253013, diff_stderr: 0.03654377238173518, dims: [{label: z, importance: 0.58937298952045403}]}
  - {channel: c1_dot, importance: 0.97609053470502738, score: 21.596860003479044, diff_stderr: 0.041646574438375931, dims: [{label: C_1_dot.x, importance: 0.77958269902462141}, {label: C_1_dot.y, importance: 0}, {label: C_1_dot.z, importance: 0.63234417598813197}]}
  - {channel: x, importance: -0.9412104683981225, score: 1753.4499498864764, diff_stderr: 0.31099356910201165, dims: [{label: x, importance: -0.9412104683981225}]}
