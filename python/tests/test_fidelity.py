"""obspace's tasks against Gymnasium's own -v4 MuJoCo tasks on this machine.

Both environments are put in the same state (set_state), given the same
action, and compared: the observation (obspace's OAI against Gymnasium's),
the reward and its terms, termination and the next state; then over short
rollouts from the same state; then the reset distributions. obspace runs on
Debian's MuJoCo 2.2.2 with MJCF files of its own, Gymnasium on the
index's mujoco (python/requirements.txt pins 2.3.7) with its own files, so
the numbers differ by rounding: the bounds below are what that allows.

    .venv/bin/python python/tests/test_fidelity.py --table   # the measured table (docs/python.md)

Skipped with one line where gymnasium or mujoco is not importable."""

import sys
import unittest
import warnings

import numpy as np

import obspace

try:
    import gymnasium
    import mujoco
except ImportError:
    gymnasium = None

TASKS = [("Hopper-v4", "hopper"), ("Walker2d-v4", "walker2d"), ("HalfCheetah-v4", "half_cheetah"),
         ("InvertedDoublePendulum-v4", "inverted_double_pendulum"), ("Ant-v4", "ant")]
STATES = 200       # states per task for the per-step comparison
ROLLOUT = 20       # steps of each short rollout
RESETS = 300       # resets per task for the reset distribution

# Per-step bounds, relative to 1 + |value|: the observation is float32 in
# obspace (float64 in Gymnasium), the reward and the state are float64 on
# both sides; what is left is MuJoCo 2.2.2 against 2.3.7 and two model files.
OBS_TOL = 1e-5
REWARD_TOL = 1e-6
STATE_TOL = 1e-9
ROLLOUT_TOL = 1e-6


def pair(gym_id, task):
    warnings.filterwarnings("ignore", category=DeprecationWarning)
    g = gymnasium.make(gym_id).unwrapped
    o = obspace.make(task, "oai")
    g.reset(seed=0)
    o.reset(seed=0)
    return g, o


def gym_terms(g, gym_id, action, info):
    """Gymnasium's reward terms of the step just taken, in obspace's names."""
    if gym_id == "InvertedDoublePendulum-v4":
        return {}
    terms = {"ctrl_cost": -float(g.control_cost(action))}
    terms["forward"] = float(info["reward_forward"] if "reward_forward" in info else
                             g._forward_reward_weight * info["x_velocity"])
    if gym_id != "HalfCheetah-v4":
        terms["healthy"] = float(g.healthy_reward)
    return terms


def rel(a, b):
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return float(np.max(np.abs(a - b) / (1.0 + np.abs(b)))) if a.size else 0.0


def per_step(gym_id, task, states=STATES):
    """Worst relative differences over `states` states met along random
    rollouts of Gymnasium's env, each stepped once from the same state."""
    g, o = pair(gym_id, task)
    rng = np.random.default_rng(0)
    worst = {"obs": 0.0, "reward": 0.0, "terms": 0.0, "qpos": 0.0, "qvel": 0.0, "next_obs": 0.0}
    ends = mismatched = 0
    g.reset(seed=1)
    for t in range(states):
        qpos, qvel = g.data.qpos.copy(), g.data.qvel.copy()
        # Both from the same fresh state (set_state runs mj_forward on each).
        g.set_state(qpos, qvel)
        obs_o = o.set_state(qpos, qvel)
        worst["obs"] = max(worst["obs"], rel(obs_o, g._get_obs()))
        a = rng.uniform(-1, 1, g.action_space.shape).astype(np.float32)
        gobs, gr, gterm, gtrunc, ginfo = g.step(a)
        oobs, orew, oterm, _, oinfo = o.step(a)
        worst["reward"] = max(worst["reward"], rel(orew, gr))
        gt = gym_terms(g, gym_id, a, ginfo)
        for name, value in gt.items():
            worst["terms"] = max(worst["terms"], rel(oinfo["reward_terms"][name], value))
        worst["qpos"] = max(worst["qpos"], rel(o.qpos, g.data.qpos))
        worst["qvel"] = max(worst["qvel"], rel(o.qvel, g.data.qvel))
        worst["next_obs"] = max(worst["next_obs"], rel(oobs, gobs))
        mismatched += int(bool(gterm) != bool(oterm))
        ends += int(bool(gterm))
        if gterm:
            g.reset(seed=1000 + t)
    return worst, mismatched, ends


def rollouts(gym_id, task, episodes=5, steps=ROLLOUT):
    """Worst state difference after `steps` steps from the same start."""
    g, o = pair(gym_id, task)
    rng = np.random.default_rng(1)
    worst, n = 0.0, 0
    for ep in range(episodes):
        g.reset(seed=ep)
        qpos, qvel = g.data.qpos.copy(), g.data.qvel.copy()
        g.set_state(qpos, qvel)
        o.set_state(qpos, qvel)
        for _ in range(steps):
            a = rng.uniform(-1, 1, g.action_space.shape).astype(np.float32)
            _, _, gterm, _, _ = g.step(a)
            _, _, oterm, _, _ = o.step(a)
            if gterm or oterm:
                break
        worst = max(worst, rel(o.qpos, g.data.qpos), rel(o.qvel, g.data.qvel))
        n += 1
    return worst, n


def reset_spread(gym_id, task, resets=RESETS):
    """Per-dimension mean and standard deviation of the reset state's offset
    from the model's initial state, for Gymnasium's env and obspace's."""
    g, o = pair(gym_id, task)
    init = np.concatenate([g.init_qpos, g.init_qvel])
    gs, os_ = [], []
    for s in range(resets):
        g.reset(seed=s)
        o.reset(seed=s)
        gs.append(np.concatenate([g.data.qpos, g.data.qvel]) - init)
        os_.append(o.state_vector() - init)
    return np.array(gs), np.array(os_)


@unittest.skipIf(gymnasium is None, "gymnasium or mujoco is not importable (scripts/setup.sh installs them into .venv)")
class AgainstGymnasium(unittest.TestCase):
    def test_per_step_from_identical_states(self):
        for gym_id, task in TASKS:
            with self.subTest(task=gym_id):
                worst, mismatched, _ = per_step(gym_id, task)
                self.assertLess(worst["obs"], OBS_TOL, worst)
                self.assertLess(worst["next_obs"], OBS_TOL, worst)
                self.assertLess(worst["reward"], REWARD_TOL, worst)
                self.assertLess(worst["terms"], REWARD_TOL, worst)
                self.assertLess(worst["qpos"], STATE_TOL, worst)
                self.assertLess(worst["qvel"], STATE_TOL, worst)
                self.assertEqual(mismatched, 0)

    def test_short_rollouts_stay_together(self):
        for gym_id, task in TASKS:
            with self.subTest(task=gym_id):
                worst, _ = rollouts(gym_id, task)
                self.assertLess(worst, ROLLOUT_TOL)

    def test_reset_distributions_match(self):
        for gym_id, task in TASKS:
            with self.subTest(task=gym_id):
                gs, os_ = reset_spread(gym_id, task)
                g_sd, o_sd = gs.std(axis=0), os_.std(axis=0)
                noisy = g_sd > 0
                # Dimensions without reset noise have none in obspace either.
                np.testing.assert_array_equal(o_sd[~noisy], 0.0)
                # 300 resets: a standard deviation is known to about 4%; 20% is
                # five standard errors, and the means (not zero where MuJoCo
                # renormalises a quaternion) sit within five of Gymnasium's.
                ratio = o_sd[noisy] / g_sd[noisy]
                self.assertTrue(np.all((ratio > 0.8) & (ratio < 1.25)), ratio)
                se = np.sqrt(2.0 / len(gs)) * g_sd[noisy]
                gap = np.abs(os_.mean(axis=0) - gs.mean(axis=0))[noisy]
                self.assertTrue(np.all(gap < 5 * se), gap / se)
                self.assertLessEqual(float(np.abs(os_).max()), float(np.abs(gs).max()) * 1.25 + 1e-12)


def table():
    print(f"MuJoCo: obspace {obspace_mujoco()}, Gymnasium's env on mujoco {mujoco.__version__}; "
          f"gymnasium {gymnasium.__version__}")
    print()
    print(f"| task | observation | next state qpos | next state qvel | reward | reward terms | "
          f"terminations (same / all) | state after {ROLLOUT} steps | reset sd ratio |")
    print("|---|---|---|---|---|---|---|---|---|")
    for gym_id, task in TASKS:
        worst, mismatched, ends = per_step(gym_id, task)
        roll, _ = rollouts(gym_id, task)
        gs, os_ = reset_spread(gym_id, task)
        noisy = gs.std(axis=0) > 0
        ratio = os_.std(axis=0)[noisy] / gs.std(axis=0)[noisy]
        terms = f"{worst['terms']:.1e}" if gym_id != "InvertedDoublePendulum-v4" else "n/a"
        print(f"| {gym_id} | {max(worst['obs'], worst['next_obs']):.1e} | {worst['qpos']:.1e} | "
              f"{worst['qvel']:.1e} | {worst['reward']:.1e} | {terms} | {ends - mismatched} / {ends} | "
              f"{roll:.1e} | {ratio.min():.2f}-{ratio.max():.2f} |")


def obspace_mujoco():
    import subprocess
    out = subprocess.run([obspace.cli(), "--version"], capture_output=True, text=True).stdout
    for part in out.replace(";", "\n").splitlines():
        if "MuJoCo" in part:
            return part.strip().replace("MuJoCo ", "")
    return "2.2.2 (Debian)"


if __name__ == "__main__":
    if "--table" in sys.argv:
        if gymnasium is None:
            sys.exit("test_fidelity: gymnasium or mujoco is not importable; use .venv/bin/python")
        table()
    else:
        unittest.main()
