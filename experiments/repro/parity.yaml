# Reproduction, learning parity of the SAC itself (docs/reproduction.md):
# Hopper-v4 and Walker2d-v4 with the default observation (OAI), 5 seeds,
# 200k steps, lr 1e-3 for actor and critics, a fixed entropy coefficient of
# 0.2 (SB3 ent_coef=0.2), learning_starts 10000, [256,256], batch 256, so the
# curves can be set beside published SAC curves at 100k and 200k steps.
# Rerun: build/obspace run experiments/repro/parity.yaml --out results/repro/parity
# sac.gemm: openblas: the kernel that trained the committed results (the
# default became onednn on 2026-12-19; docs/performance.md).
name: repro-parity
tasks: [Hopper-v4, Walker2d-v4]
spaces: [oai]
seeds: 5
steps: 200000
sac_preset: sb3
set: {sac.learning_rate: 1e-3, sac.ent_coef: 0.2, sac.learning_starts: 10000, sac.hidden: [256, 256], sac.batch_size: 256, sac.gemm: openblas}
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
report_at: [100000, 200000]
# The published curves the parity runs are compared with (docs/reproduction.md):
# Tianshou's SAC benchmark, mean and one standard deviation over 10 seeds,
# every 5k steps, drawn in the report's figures.
reference:
  Hopper-v4:
    label: "Tianshou SAC, 10 seeds"
    source: "github.com/thu-ml/tianshou examples/mujoco/benchmark/Hopper-v3/sac/test_rew_10seeds.csv (env_step, rew, rew:shaded; first 200k)"
    steps: [0, 5000, 10000, 15000, 20000, 25000, 30000, 35000, 40000, 45000, 50000, 55000, 60000, 65000, 70000, 75000, 80000, 85000, 90000, 95000, 100000, 105000, 110000, 115000, 120000, 125000, 130000, 135000, 140000, 145000, 150000, 155000, 160000, 165000, 170000, 175000, 180000, 185000, 190000, 195000, 200000]
    mean: [47.4556, 275.7761, 282.0917, 336.6352, 350.7719, 393.867, 493.3881, 535.254, 1029.6053, 705.2766, 851.1729, 1182.7687, 930.261, 1422.8022, 1387.1509, 1521.7049, 1523.1274, 1787.7521, 1765.9052, 2079.4099, 2613.4592, 2505.2093, 1882.9724, 2251.6213, 2083.6742, 2037.7974, 2447.5492, 2434.7552, 2720.4292, 2583.2391, 2782.7663, 2899.1311, 2912.7348, 2908.8992, 2830.1015, 3058.4135, 2800.0321, 2993.8637, 2382.8887, 3015.8118, 3234.4156]
    sd: [36.0937, 59.4556, 46.6158, 45.5268, 59.4432, 94.7212, 205.9798, 222.4849, 793.9815, 641.1404, 372.5027, 721.6847, 399.8715, 1090.8127, 1089.2428, 1072.2036, 812.4802, 997.5609, 1035.8665, 1125.9664, 990.7811, 1014.8763, 903.8805, 1015.3205, 1150.8883, 1069.9703, 1104.9526, 991.8537, 934.5695, 1002.1706, 827.8125, 683.8363, 704.0542, 758.2095, 582.8762, 416.2314, 969.0885, 707.68, 1161.7076, 506.8064, 314.1973]
  Walker2d-v4:
    label: "Tianshou SAC, 10 seeds"
    source: "github.com/thu-ml/tianshou examples/mujoco/benchmark/Walker2d-v3/sac/test_rew_10seeds.csv (env_step, rew, rew:shaded; first 200k)"
    steps: [0, 5000, 10000, 15000, 20000, 25000, 30000, 35000, 40000, 45000, 50000, 55000, 60000, 65000, 70000, 75000, 80000, 85000, 90000, 95000, 100000, 105000, 110000, 115000, 120000, 125000, 130000, 135000, 140000, 145000, 150000, 155000, 160000, 165000, 170000, 175000, 180000, 185000, 190000, 195000, 200000]
    mean: [6.442, 384.2125, 311.4904, 341.5975, 332.6649, 381.5184, 396.9952, 428.0762, 538.719, 613.2465, 695.3813, 867.3111, 821.5923, 724.8063, 869.673, 887.8157, 842.7084, 934.1402, 843.5223, 1145.929, 1305.246, 982.3865, 1438.316, 1684.2845, 1576.6348, 1635.8776, 1260.5658, 1870.8694, 1804.7263, 1733.9893, 1981.0082, 2061.6254, 2199.765, 2295.9367, 2374.0511, 2230.0855, 2253.6271, 2155.7215, 2449.8378, 1713.5455, 2530.5179]
    sd: [12.7772, 91.1295, 92.4643, 61.666, 99.9772, 156.4263, 101.5131, 112.466, 425.0536, 440.9208, 413.9007, 429.0798, 626.4058, 548.7352, 605.068, 670.5667, 595.3462, 445.0447, 707.1264, 693.5426, 795.0855, 559.6456, 897.6387, 980.9338, 973.7348, 1040.758, 771.0769, 948.5044, 1012.1946, 1143.5478, 1216.2987, 1290.993, 1182.4863, 1338.0812, 1184.7679, 1255.8343, 1346.9405, 1412.9678, 1421.6176, 1319.3, 1300.063]
