"""The Python layer's contract: Gymnasium API types, shapes and dtypes,
seeding, episode ends, clear errors, observation values against the MuJoCo
state, layout slicing and results loaded from folders made here. With gymnasium,
stable-baselines3 and mujoco (scripts/setup.sh puts them in .venv):
test_gymnasium.py and test_fidelity.py."""

import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import obspace

SRC = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

try:
    import gymnasium
except ImportError:
    gymnasium = None


def rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out, rewards = [obs], []
    for a in actions:
        obs, r, term, trunc, _ = env.step(a)
        out.append(obs)
        rewards.append(r)
        if term or trunc:
            break
    return np.array(out), np.array(rewards)


class ApiContract(unittest.TestCase):
    def test_types_shapes_and_dtypes(self):
        for task, dim, nu in [("hopper", 11, 3), ("inverted_double_pendulum", 11, 1), ("ant", 27, 8),
                              ("walker2d", 17, 6)]:
            with self.subTest(task=task):
                env = obspace.make(task)
                self.assertEqual(env.observation_space.shape, (dim,))
                self.assertEqual(env.observation_space.dtype, np.float32)
                self.assertEqual(env.action_space.shape, (nu,))
                self.assertEqual(env.action_space.dtype, np.float32)
                np.testing.assert_array_equal(env.action_space.low, -np.ones(nu, np.float32))
                np.testing.assert_array_equal(env.action_space.high, np.ones(nu, np.float32))
                obs, info = env.reset(seed=1)
                self.assertIsInstance(obs, np.ndarray)
                self.assertEqual(obs.dtype, np.float32)
                self.assertEqual(obs.shape, (dim,))
                self.assertIsInstance(info, dict)
                a = env.action_space.sample()
                self.assertEqual(a.dtype, np.float32)
                self.assertTrue(env.action_space.contains(a))
                obs, reward, terminated, truncated, info = env.step(a)
                self.assertEqual(obs.shape, (dim,))
                self.assertIsInstance(reward, float)
                self.assertIsInstance(terminated, bool)
                self.assertIsInstance(truncated, bool)
                self.assertIn("reward_terms", info)
                self.assertAlmostEqual(sum(info["reward_terms"].values()), reward, places=9)
                self.assertFalse(info["unstable"])
                self.assertIs(env.unwrapped, env)
                env.close()

    def test_a_space_and_history(self):
        env = obspace.make("hopper", space="ours", history=2)
        self.assertEqual(env.observation_space.shape, (2 * 19 + 3,))
        self.assertEqual(env.space, "ours@h2")
        env = obspace.make("hopper", space="ours@h2")
        self.assertEqual(env.observation_space.shape, (41,))

    def test_each_step_returns_a_new_array(self):
        env = obspace.make("hopper")
        o0, _ = env.reset(seed=0)
        o1 = env.step(np.zeros(3))[0]
        self.assertFalse(np.shares_memory(o0, o1))
        self.assertFalse(np.array_equal(o0, o1))


class Seeding(unittest.TestCase):
    def test_same_seed_same_trajectory(self):
        actions = np.random.default_rng(0).uniform(-1, 1, size=(200, 3)).astype(np.float32)
        a = obspace.make("hopper", space="ours+x")
        b = obspace.make("hopper", space="ours+x")
        oa, ra = rollout(a, 5, actions)
        ob, rb = rollout(b, 5, actions)
        np.testing.assert_array_equal(oa, ob)
        np.testing.assert_array_equal(ra, rb)
        oc, _ = rollout(b, 6, actions)
        self.assertFalse(np.array_equal(oa[0], oc[0]))

    def test_reset_without_seed_continues_the_stream(self):
        a, b = obspace.make("hopper"), obspace.make("hopper")
        a.reset(seed=3)
        first = a.reset()[0]
        b.reset(seed=3)
        self.assertTrue(np.array_equal(b.reset()[0], first))

    def test_make_seed_seeds_the_first_reset(self):
        a, b = obspace.make("walker2d", seed=9), obspace.make("walker2d")
        np.testing.assert_array_equal(a.reset()[0], b.reset(seed=9)[0])


class EpisodeEnds(unittest.TestCase):
    def test_step_after_termination_needs_reset(self):
        env = obspace.make("hopper")
        env.reset(seed=0)
        big = np.ones(3, np.float32)
        for _ in range(1000):
            _, _, terminated, truncated, _ = env.step(big)
            if terminated or truncated:
                break
        self.assertTrue(terminated)
        with self.assertRaisesRegex(RuntimeError, "Reset"):
            env.step(big)
        obs, _ = env.reset()
        self.assertEqual(obs.shape, (11,))
        env.step(np.zeros(3))

    def test_time_limit_truncates(self):
        env = obspace.make("half_cheetah")
        env.reset(seed=0)
        for t in range(1000):
            _, _, terminated, truncated, _ = env.step(np.zeros(6))
            self.assertFalse(terminated)
        self.assertTrue(truncated)


class Errors(unittest.TestCase):
    def test_bad_action_shape_is_a_value_error(self):
        env = obspace.make("hopper")
        env.reset(seed=0)
        with self.assertRaisesRegex(ValueError, r"action has shape \(2,\); task 'hopper' needs shape \(3,\)"):
            env.step(np.zeros(2))
        with self.assertRaisesRegex(ValueError, r"needs shape \(3,\)"):
            env.step(np.zeros((1, 3)))

    def test_bad_task_space_and_seed(self):
        with self.assertRaisesRegex(ValueError, "unknown task 'nosuch'.*hopper"):
            obspace.make("nosuch")
        with self.assertRaisesRegex(ValueError, "unknown channel or preset 'q_bogus'"):
            obspace.make("hopper", space="q_jt,q_bogus")
        with self.assertRaisesRegex(ValueError, "history=99"):
            obspace.make("hopper", history=99)
        with self.assertRaisesRegex(ValueError, "seed"):
            obspace.make("hopper").reset(seed=-1)

    def test_errors_are_python_exceptions_of_one_line(self):
        env = obspace.make("hopper")
        cases = [
            (ValueError, r"seed=1180591620717411303424 must be in 0\.\.9007199254740991", lambda: env.reset(seed=2**70)),
            (ValueError, r"seed=-3 must be in", lambda: obspace.make("hopper", seed=-3)),
            (TypeError, r"seed='a' must be an int or None, not str", lambda: env.reset(seed="a")),
            (TypeError, r"seed=1\.5 must be an int", lambda: env.reset(seed=1.5)),
            (TypeError, r"task=3 must be a str, not int", lambda: obspace.make(3)),
            (TypeError, r"space=None must be a str", lambda: obspace.make("hopper", space=None)),
            (TypeError, r"history='2' must be an int", lambda: obspace.make("hopper", history="2")),
            (TypeError, r"action='x' is not an array of numbers", lambda: env.step("x")),
            (TypeError, r"seed=None: train needs an int seed", lambda: obspace.train("hopper", seed=None)),
        ]
        for kind, pattern, call in cases:
            with self.assertRaisesRegex(kind, pattern) as cm:
                call()
            self.assertEqual(len(str(cm.exception).splitlines()), 1, str(cm.exception))
        self.assertEqual(obspace.make("hopper").reset(seed=obspace.MAX_SEED)[0].shape, (11,))

    def test_a_task_files_own_preset(self):
        models = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "models")
        with tempfile.TemporaryDirectory() as d:
            shutil.copy(os.path.join(models, "strider.xml"), os.path.join(d, "strider.xml"))
            with open(os.path.join(models, "tasks", "strider.yaml")) as f:
                text = f.read().replace("model: ../strider.xml", "model: strider.xml")
            text = text.replace("presets:\n", "presets:\n  imu: [sensor:imu_gyro, sensor:imu_acc]\n")
            path = os.path.join(d, "robot.yaml")
            with open(path, "w") as f:
                f.write(text)
            env = obspace.make(path, space="imu")
            self.assertEqual(env.layout.names, ["sensor:imu_gyro", "sensor:imu_acc"])
            self.assertEqual(env.reset(seed=0)[0].shape, (6,))
            with self.assertRaisesRegex(ValueError, "task 'strider' presets: imu, rs"):
                obspace.make(path, space="imux")


class Values(unittest.TestCase):
    def test_hopper_observation_is_gyms_formula_of_the_state(self):
        env = obspace.make("hopper")
        env.reset(seed=2)
        rng = np.random.default_rng(1)
        for _ in range(50):
            obs, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 3).astype(np.float32))
            want = np.concatenate([env.qpos[1:], np.clip(env.qvel, -10, 10)]).astype(np.float32)
            np.testing.assert_array_equal(obs, want)
            if term or trunc:
                break

    def test_layout_slices_by_name(self):
        env = obspace.make("hopper", space="ours@h2")
        lay = env.layout
        self.assertEqual(lay.names, ["q_jt", "q_jt_dot", "theta", "theta_dot", "c1_ddot", "z", "c1_dot"])
        self.assertEqual(len(lay.labels), env.observation_space.shape[0])
        obs, _ = env.reset(seed=0)
        obs, *_ = env.step(np.zeros(3))
        # The root height is Hopper's rootz (qpos[1]); o_{t-1}'s copy follows.
        self.assertAlmostEqual(float(obs[lay["z"]][0]), env.qpos[1], places=6)
        self.assertEqual(len(lay.slices("z")), 2)
        self.assertEqual(lay["q_jt"].stop - lay["q_jt"].start, 3)
        self.assertIn("action_history", lay)
        with self.assertRaisesRegex(KeyError, "no channel 'w_i'"):
            lay["w_i"]

    def test_sensor_channels_of_a_file_task(self):
        env = obspace.make("strider", space="rs")
        obs, _ = env.reset(seed=0)
        obs, *_ = env.step(np.zeros(4, np.float32))
        # The knee encoder reads the joint's qpos (strider: qpos = rootx, rootz, rooty, hip_f, knee_f, ...).
        self.assertEqual(obs[env.layout["sensor:enc_knee_f"]][0], np.float32(env.qpos[4]))


def run_cli(*args):
    r = subprocess.run([obspace.cli()] + list(args), capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(r.stderr)
    return r.stdout


class SetState(unittest.TestCase):
    def test_set_state_observes_that_state(self):
        env = obspace.make("hopper", "oai")
        env.reset(seed=0)
        qpos, qvel = env.qpos + 0.01, env.qvel - 0.02
        obs = env.set_state(qpos, qvel)
        np.testing.assert_array_equal(env.qpos, qpos)
        np.testing.assert_array_equal(env.qvel, qvel)
        # OAI: qpos without x, then qvel (clipped to +-10).
        np.testing.assert_allclose(obs, np.concatenate([qpos[1:], qvel]).astype(np.float32))
        np.testing.assert_array_equal(env.state_vector(), np.concatenate([qpos, qvel]))
        a = np.full(3, 0.3, np.float32)
        first = env.step(a)
        env.set_state(qpos, qvel)
        again = env.step(a)
        np.testing.assert_array_equal(first[0], again[0])
        self.assertEqual(first[1], again[1])

    def test_set_state_errors(self):
        env = obspace.make("hopper", "oai")
        with self.assertRaisesRegex(RuntimeError, "reset"):
            env.set_state(np.zeros(6), np.zeros(6))
        env.reset(seed=0)
        with self.assertRaisesRegex(ValueError, "qpos of 5 .* nq = 6"):
            env.set_state(np.zeros(5), np.zeros(6))
        with self.assertRaisesRegex(ValueError, "1-d"):
            env.set_state(np.zeros((2, 6)), np.zeros(6))


class Results(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="obspace_py_")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_load_an_experiment_folder(self):
        exp = os.path.join(self.tmp, "exp.yaml")
        with open(exp, "w") as f:
            f.write("name: pytest\ntasks: [inverted_double_pendulum]\nspaces: [oai, rs]\nseeds: 1\nsteps: 600\n"
                    "sac_preset: paper\neval_freq: 300\neval_episodes: 2\ntest_episodes: 2\n"
                    "set: {sac.learning_starts: 200}\n")
        out = os.path.join(self.tmp, "exp")
        run_cli("run", exp, "--out", out, "--jobs", "2", "--no-report")
        res = obspace.load(out)
        self.assertEqual(sorted(res["trials"]["space"].tolist()), ["oai", "rs"])
        self.assertTrue(all(s == "done" for s in res["trials"]["status"]))
        self.assertEqual(res["trials"]["all_score"].dtype, np.float64)
        ev = res["evaluations"]
        self.assertEqual(sorted(set(ev["step"].tolist())), [300.0, 600.0])
        self.assertEqual(len(ev["mean"]), 4)
        self.assertGreater(len(res["episodes"]["return"]), 0)
        self.assertEqual(res["searches"], {})
        try:
            import pandas
        except ImportError:
            return
        frames = obspace.load(out, as_pandas=True)
        self.assertIsInstance(frames["trials"], pandas.DataFrame)
        self.assertEqual(sorted(frames["trials"]["space"]), ["oai", "rs"])
        self.assertEqual(len(frames["evaluations"]), 4)
        self.assertAlmostEqual(frames["evaluations"]["mean"].sum(), float(ev["mean"].sum()))

    def test_train_from_python_returns_its_curves(self):
        run = os.path.join(self.tmp, "train")
        res = obspace.train("inverted_double_pendulum", space="rs", steps=400, seed=1, sac="paper", run=run,
                            sets={"sac.learning_starts": 100, "eval_freq": 200, "test_episodes": 1})
        self.assertEqual(res["evaluations"]["step"].tolist(), [200.0, 400.0])
        self.assertIn("all", res["scores"])
        self.assertGreater(len(res["episodes"]["return"]), 0)

    def test_train_with_a_privileged_critic(self):
        run = os.path.join(self.tmp, "train_critic")
        res = obspace.train("inverted_double_pendulum", space="rs@realistic", steps=300, seed=1, sac="paper",
                            run=run, critic_space="gc", sets={"sac.learning_starts": 100, "eval_freq": 300,
                                                              "test_episodes": 1})
        self.assertEqual(res["evaluations"]["step"].tolist(), [300.0])
        with open(os.path.join(run, "config.yaml")) as f:
            self.assertIn("critic_space: gc", f.read())

    def test_search_from_python_returns_its_decisions(self):
        out = os.path.join(self.tmp, "search")
        res = obspace.search("inverted_double_pendulum", steps=400, out=out,
                             sets={"sac.learning_starts": 100}, extra=["--no-prune"])
        (job, decisions), = res["searches"].items()
        self.assertIn("inverted_double_pendulum", job)
        self.assertEqual(decisions["index"][0], 0.0)
        self.assertEqual(decisions["space"][0], "rs")
        self.assertGreater(len(decisions["group"]), 1)
        # The answer per seed, from the job's result.yaml.
        answer = res["selected"][job]
        self.assertEqual(answer["seed"], 0)
        self.assertEqual(answer["K"], 400)
        self.assertIsInstance(answer["selected_space"], str)
        self.assertIsInstance(answer["score"], float)
        self.assertIn(answer["selected_space"], list(decisions["best_after"]))
        try:
            import pandas  # noqa: F401
        except ImportError:
            return
        table = obspace.load(out, as_pandas=True)["selected"]
        self.assertEqual(list(table["job"]), [job])
        self.assertEqual(table["selected_space"][0], answer["selected_space"])

    def test_fast_search_from_python_records_its_race(self):
        out = os.path.join(self.tmp, "search-fast")
        res = obspace.search("inverted_double_pendulum", steps=1500, out=out, fast=True,
                             sets={"sac.learning_starts": 100}, extra=["--no-prune"])
        (job, decisions), = res["searches"].items()
        self.assertIn("stopped_at", decisions)
        self.assertEqual(decisions["stopped_at"][0], 0.0)  # the start space trains all K steps
        with self.assertRaisesRegex(RuntimeError, "0.5:-1"):
            obspace.search("inverted_double_pendulum", steps=1500, out=os.path.join(self.tmp, "bad"), race="0.5:-1")

    def test_load_errors(self):
        with self.assertRaises(FileNotFoundError):
            obspace.load(os.path.join(self.tmp, "nothing"))
        empty = os.path.join(self.tmp, "empty")
        os.makedirs(empty, exist_ok=True)
        with self.assertRaisesRegex(ValueError, "no obspace results"):
            obspace.load(empty)


if __name__ == "__main__":
    unittest.main()
