"""obspace's environments under the real Gymnasium and Stable-Baselines3:
gymnasium's env checker on every shipped task, its wrappers and vector
environments, and SB3's SAC training on an obspace environment.

Skipped, with one line saying why, where gymnasium or stable-baselines3 is
not importable (scripts/setup.sh installs them into .venv; an offline
machine has neither)."""

import csv
import os
import tempfile
import unittest
import warnings

import numpy as np

import obspace

try:
    import gymnasium
    from gymnasium.utils.env_checker import check_env
except ImportError:
    gymnasium = None

try:
    import stable_baselines3
except ImportError:
    stable_baselines3 = None

NO_GYM = "gymnasium is not importable (scripts/setup.sh installs it into .venv)"
NO_SB3 = "stable-baselines3 is not importable (scripts/setup.sh installs it into .venv)"


def quiet():
    """Gymnasium's deprecation notes for -v4 ids (ours mirror the -v4 tasks)."""
    warnings.filterwarnings("ignore", category=DeprecationWarning)


@unittest.skipIf(gymnasium is None, NO_GYM)
class Registration(unittest.TestCase):
    def test_every_shipped_task_is_registered_and_passes_check_env(self):
        ids = obspace.gymnasium_ids()
        for want in ("obspace/Hopper-v4", "obspace/Walker2d-v4", "obspace/HalfCheetah-v4",
                     "obspace/InvertedDoublePendulum-v4", "obspace/Ant-v4", "obspace/Strider-v0"):
            self.assertIn(want, ids)
        for gym_id in ids:
            with self.subTest(id=gym_id), warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                env = gymnasium.make(gym_id)
                self.assertIsInstance(env.unwrapped, gymnasium.Env)
                self.assertEqual(env.spec.max_episode_steps, env.unwrapped.max_episode_steps)
                check_env(env.unwrapped, skip_render_check=True)
                # The checker's warnings are failures too, but for the one
                # Gymnasium's own MuJoCo tasks get as well: their observation
                # Box is unbounded, and so is ours (nominal bounds are
                # env.unwrapped.nominal_low/high).
                bad = [str(w.message) for w in caught if "env_checker" in str(w.filename)
                       and "infinity" not in str(w.message)]
                self.assertEqual(bad, [], gym_id)
                env.close()

    def test_make_takes_the_space_and_other_arguments(self):
        env = gymnasium.make("obspace/Hopper-v4", space="ours")
        self.assertEqual(env.observation_space.shape, (19,))
        self.assertIn("z", env.unwrapped.layout)
        env = gymnasium.make("obspace/Hopper-v4", space="oai", history=2)
        self.assertEqual(env.observation_space.shape, obspace.make("hopper", "oai", history=2).observation_space.shape)
        self.assertGreater(env.observation_space.shape[0], 22)
        with self.assertRaisesRegex(ValueError, "nosuch"):
            gymnasium.make("obspace/Hopper-v4", space="nosuch")

    def test_seeded_resets_repeat_through_make(self):
        a = gymnasium.make("obspace/Walker2d-v4")
        b = gymnasium.make("obspace/Walker2d-v4")
        np.testing.assert_array_equal(a.reset(seed=4)[0], b.reset(seed=4)[0])
        self.assertFalse(np.array_equal(a.reset(seed=4)[0], a.reset(seed=5)[0]))


@unittest.skipIf(gymnasium is None, NO_GYM)
class Wrappers(unittest.TestCase):
    def setUp(self):
        quiet()

    def test_time_limit_truncates(self):
        env = gymnasium.wrappers.TimeLimit(obspace.make("inverted_double_pendulum"), max_episode_steps=7)
        env.reset(seed=0)
        ends = []
        for _ in range(7):
            _, _, term, trunc, _ = env.step(np.zeros(1, np.float32))
            ends.append((term, trunc))
            if term:
                break
        if not ends[-1][0]:
            self.assertEqual(len(ends), 7)
            self.assertTrue(ends[-1][1])

    def test_record_episode_statistics_sums_the_rewards(self):
        env = gymnasium.wrappers.RecordEpisodeStatistics(gymnasium.make("obspace/Hopper-v4"))
        env.reset(seed=1)
        env.action_space.seed(1)
        total, length = 0.0, 0
        while True:
            _, r, term, trunc, info = env.step(env.action_space.sample())
            total += r
            length += 1
            if term or trunc:
                break
        self.assertIn("episode", info)
        self.assertAlmostEqual(float(info["episode"]["r"]), total, places=4)
        self.assertEqual(int(info["episode"]["l"]), length)

    def test_normalize_observation_and_frame_stack(self):
        env = gymnasium.wrappers.NormalizeObservation(gymnasium.make("obspace/HalfCheetah-v4"))
        obs, _ = env.reset(seed=0)
        env.action_space.seed(0)
        seen = [obs]
        for _ in range(200):
            obs, *_ = env.step(env.action_space.sample())
            seen.append(obs)
        seen = np.array(seen)
        self.assertEqual(seen.shape[1], 17)
        # Normalised: near zero mean and unit scale over what it has seen.
        self.assertLess(float(np.abs(seen[50:].mean(axis=0)).max()), 1.5)
        stacked = gymnasium.wrappers.FrameStackObservation(gymnasium.make("obspace/Hopper-v4"), stack_size=3)
        first, _ = stacked.reset(seed=2)
        self.assertEqual(first.shape, (3, 11))
        np.testing.assert_array_equal(first[0], first[2])  # padded with the reset observation
        nxt, *_ = stacked.step(np.zeros(3, np.float32))
        np.testing.assert_array_equal(nxt[1], first[2])

    def test_action_wrappers(self):
        env = gymnasium.wrappers.RescaleAction(gymnasium.make("obspace/Hopper-v4"), min_action=0.0, max_action=2.0)
        env.reset(seed=0)
        env.step(np.full(3, 1.0, np.float32))  # the middle of [0, 2]: zero torque
        env = gymnasium.wrappers.ClipAction(gymnasium.make("obspace/Hopper-v4"))
        env.reset(seed=0)
        env.step(np.full(3, 5.0, np.float32))


@unittest.skipIf(gymnasium is None, NO_GYM)
class VectorEnvs(unittest.TestCase):
    def setUp(self):
        quiet()

    def rollout(self, venv, steps=60):
        obs, _ = venv.reset(seed=[3, 4])
        out = [obs]
        rng = np.random.default_rng(0)
        for _ in range(steps):
            a = rng.uniform(-1, 1, (2, 3)).astype(np.float32)
            obs, rew, term, trunc, _ = venv.step(a)
            out.append(obs)
            self.assertEqual(rew.shape, (2,))
        return np.array(out)

    def test_sync_and_async_agree(self):
        def fn(max_steps):
            return lambda: gymnasium.make("obspace/Hopper-v4", max_episode_steps=max_steps)
        sync = gymnasium.vector.SyncVectorEnv([fn(25), fn(25)])
        self.assertEqual(sync.observation_space.shape, (2, 11))
        self.assertEqual(sync.single_action_space.shape, (3,))
        a = self.rollout(sync)
        sync.close()
        asyn = gymnasium.vector.AsyncVectorEnv([fn(25), fn(25)])
        b = self.rollout(asyn)
        asyn.close()
        # Episodes end at 25 steps at the latest and reset themselves.
        np.testing.assert_array_equal(a, b)
        self.assertFalse(np.array_equal(a[:, 0], a[:, 1]))  # the two seeds differ

    def test_make_vec(self):
        venv = gymnasium.make_vec("obspace/InvertedDoublePendulum-v4", num_envs=3, vectorization_mode="sync")
        obs, _ = venv.reset(seed=0)
        self.assertEqual(obs.shape, (3, 11))
        for _ in range(30):
            obs, *_ = venv.step(venv.action_space.sample())
        venv.close()


@unittest.skipIf(gymnasium is None or stable_baselines3 is None, NO_SB3 if gymnasium else NO_GYM)
class StableBaselines3(unittest.TestCase):
    def setUp(self):
        quiet()

    def test_sb3_check_env(self):
        from stable_baselines3.common.env_checker import check_env as sb3_check_env
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            sb3_check_env(gymnasium.make("obspace/Hopper-v4", space="ours").unwrapped)
        self.assertEqual([str(w.message) for w in caught if "env_checker" in str(w.filename)], [])

    def test_sac_trains_and_logs(self):
        import torch
        from stable_baselines3 import SAC
        from stable_baselines3.common.logger import configure

        torch.set_num_threads(1)
        env = gymnasium.make("obspace/Hopper-v4", space="ours")
        model = SAC("MlpPolicy", env, learning_starts=500, batch_size=64, buffer_size=5000,
                    policy_kwargs={"net_arch": [64, 64]}, seed=0, device="cpu", verbose=0)
        with tempfile.TemporaryDirectory() as tmp:
            model.set_logger(configure(tmp, ["csv"]))
            model.learn(total_timesteps=2000, log_interval=1)
            with open(os.path.join(tmp, "progress.csv"), newline="") as f:
                rows = list(csv.DictReader(f))
        self.assertGreater(len(rows), 3)
        last = rows[-1]
        steps = [int(float(r["time/total_timesteps"])) for r in rows]
        self.assertEqual(steps, sorted(steps))
        self.assertGreater(steps[-1], 1000)
        losses = [float(r["train/actor_loss"]) for r in rows if r.get("train/actor_loss")]
        self.assertTrue(losses and all(np.isfinite(losses)))
        self.assertEqual(model.num_timesteps, 2000)
        obs, _ = env.reset(seed=0)
        action, _ = model.predict(obs, deterministic=True)
        self.assertEqual(action.shape, (3,))


if __name__ == "__main__":
    unittest.main()
