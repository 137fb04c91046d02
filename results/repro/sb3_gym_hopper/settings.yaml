# SB3's SAC on Gymnasium's own environment (gymnasium.make('<Task>'), mujoco from the index); written by scripts/sb3_parity.py
cell: sb3-gym
task: Hopper-v4
policy: MlpPolicy
learning_rate: 0.001
buffer_size: 1000000
learning_starts: 10000
batch_size: 256
tau: 0.005
gamma: 0.99
train_freq: 1
gradient_steps: 1
ent_coef: 0.2
target_update_interval: 1
use_sde: False
policy_kwargs: {'net_arch': [256, 256]}
device: cpu
total_timesteps: 200000
eval_freq: 10000
eval_episodes: 10
eval_deterministic: True
eval_env_seed: seed + 10000
torch_threads: 1
