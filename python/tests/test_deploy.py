"""A trained policy outside obspace: obspace.load_policy (SB3's predict),
obspace.deploy and read_layout, and policy.onnx run by onnxruntime with its
metadata, all agreeing with the obspace program's own policy.

The onnxruntime checks skip, with one line saying why, where onnxruntime is
not importable (scripts/setup.sh installs it into .venv)."""

import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import obspace

try:
    import onnxruntime
except ImportError:
    onnxruntime = None

NO_ORT = "onnxruntime is not importable (scripts/setup.sh installs it into .venv)"


def train_small(run, task="hopper", space="ours@h2"):
    obspace.train(task=task, space=space, steps=400, run=run,
                  sets={"sac.learning_starts": 100, "sac.hidden": "[32,32]", "eval_freq": 0, "test_episodes": 1})


class LoadPolicy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.run_dir = os.path.join(cls.tmp.name, "run")
        train_small(cls.run_dir)
        cls.policy = obspace.load_policy(cls.run_dir)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_predict_follows_sb3(self):
        p = self.policy
        self.assertEqual((p.obs_dim, p.act_dim, p.task, p.space), (41, 3, "hopper", "ours@h2"))
        env = obspace.make("hopper", space=p.space)
        obs, _ = env.reset(seed=0)
        action, state = p.predict(obs, deterministic=True)
        self.assertIsNone(state)
        self.assertEqual(action.shape, (3,))
        self.assertEqual(action.dtype, np.float32)
        batch, _ = p.predict(np.stack([obs, obs, obs]), deterministic=True)
        self.assertEqual(batch.shape, (3, 3))
        np.testing.assert_array_equal(batch[1], action)
        p.seed(4)
        noisy, _ = p.predict(obs)  # SB3's default: a sample
        self.assertGreater(np.max(np.abs(noisy - action)), 1e-4)
        self.assertTrue(p.action_space.contains(noisy))
        with self.assertRaises(ValueError):
            p.predict(np.zeros(5, np.float32))

    def test_same_return_as_the_obspace_program(self):
        # The loaded policy's deterministic episode scores what `obspace play` says.
        out = subprocess.run([obspace.cli(), "play", "--run", self.run_dir, "--episodes", "1", "--seed", "7"],
                             capture_output=True, text=True, check=True).stdout
        played = float(out.split("episode 0: return ")[1].split()[0])
        env = obspace.make("hopper", space=self.policy.space)
        obs, _ = env.reset(seed=7)
        total, done = 0.0, False
        while not done:
            obs, r, term, trunc, _ = env.step(self.policy.predict(obs, deterministic=True)[0])
            total += r
            done = term or trunc
        self.assertAlmostEqual(total, played, places=1)

    def test_layout_is_a_dict(self):
        lay = self.policy.layout
        self.assertEqual(lay["obs_dim"], 41)
        self.assertEqual(sum(e["size"] for e in lay["observation"]), 41)
        self.assertEqual([e["offset"] for e in lay["observation"]][:2], [0, 3])
        self.assertEqual(lay["observation"][-1]["channel"], "action_history")
        self.assertEqual([a["actuator"] for a in lay["action"]["entries"]], self.policy.action_names)
        self.assertAlmostEqual(lay["control_dt"], self.policy.dt)

    def test_errors(self):
        with self.assertRaises(ValueError):
            obspace.load_policy(os.path.join(self.tmp.name, "nothing"))


class Deploy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.run_dir = os.path.join(cls.tmp.name, "run")
        train_small(cls.run_dir, task="strider", space="sensor:imu_acc(clip=20;scale=0.1),sensor:imu_gyro,q_jt@h2")
        cls.out = os.path.join(cls.tmp.name, "deploy")
        cls.result = obspace.deploy(cls.run_dir, out=cls.out, verify=True, episodes=2)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_deploy_writes_and_verifies(self):
        r = self.result
        self.assertTrue(r["ok"])
        for key in ("onnx", "header", "source", "layout_file"):
            self.assertTrue(os.path.exists(r[key]), key)
        self.assertLessEqual(r["parity"]["c_max_diff"], 1e-5)
        self.assertLessEqual(r["parity"]["onnx_max_diff"], 1e-5)
        self.assertGreater(r["parity"]["observations"], 0)
        self.assertEqual(obspace.read_layout(self.out), r["layout"])
        self.assertEqual(r["layout"]["observation"][0]["preprocessing"], {"clip": 20, "scale": 0.1})

    def test_numpy_evaluator_matches_load_policy(self):
        # Without onnxruntime: the model read and run with numpy alone.
        from obspace import onnx_numpy
        policy = obspace.load_policy(self.run_dir)
        env = obspace.make("strider", space=policy.space)
        obs, _ = env.reset(seed=5)
        raw = obs[None].astype(np.float32).copy()
        for e in self.result["layout"]["observation"]:
            if e["channel"] == "sensor:imu_acc":
                raw[:, e["offset"]:e["offset"] + e["size"]] /= e["preprocessing"]["scale"]
        np.testing.assert_allclose(onnx_numpy.run(self.result["onnx"], raw),
                                   policy.predict(obs[None], deterministic=True)[0], atol=1e-5)
        self.assertEqual(onnx_numpy.metadata(self.result["onnx"])["task"], "strider")

    @unittest.skipIf(onnxruntime is None, NO_ORT)
    def test_onnx_matches_load_policy_on_raw_sensors(self):
        s = onnxruntime.InferenceSession(self.result["onnx"], providers=["CPUExecutionProvider"])
        (inp,), (out,) = s.get_inputs(), s.get_outputs()
        self.assertEqual((inp.name, out.name), ("obs", "actions"))
        self.assertEqual(inp.shape[1], 24)
        meta = s.get_modelmeta().custom_metadata_map
        self.assertEqual(json.loads(meta["obspace.layout"]), self.result["layout"])
        self.assertEqual(meta["task"], "strider")
        policy = obspace.load_policy(self.run_dir)
        env = obspace.make("strider", space=policy.space)
        obs, _ = env.reset(seed=3)
        rows = []
        for _ in range(20):
            rows.append(obs)
            obs, _, term, trunc, _ = env.step(policy.predict(obs, deterministic=True)[0])
            if term or trunc:
                break
        obs_batch = np.stack(rows).astype(np.float32)
        raw = obs_batch.copy()
        for e in self.result["layout"]["observation"]:  # the accelerometer before its scale, every lag
            if e["channel"] == "sensor:imu_acc":
                raw[:, e["offset"]:e["offset"] + e["size"]] /= e["preprocessing"]["scale"]
        onnx_actions = s.run(["actions"], {"obs": raw})[0]
        np.testing.assert_allclose(onnx_actions, policy.predict(obs_batch, deterministic=True)[0], atol=1e-5)
        np.testing.assert_allclose(onnx_actions, policy.predict(raw, deterministic=True, sensors=True)[0], atol=1e-5)


if __name__ == "__main__":
    unittest.main()
