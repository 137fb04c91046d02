"""Frames from Python: render_mode="rgb_array" and env.render() as
Gymnasium's MuJoCo environments give them, on every shipped task."""

import unittest

import numpy as np

import obspace

try:
    import gymnasium
except ImportError:
    gymnasium = None


class Render(unittest.TestCase):
    def test_every_task_renders_frames_that_move(self):
        for name, _ in obspace.tasks():
            with self.subTest(task=name):
                env = obspace.make(name, render_mode="rgb_array", width=96, height=64)
                env.reset(seed=0)
                first = env.render()
                self.assertEqual(first.shape, (64, 96, 3))
                self.assertEqual(first.dtype, np.uint8)
                self.assertGreater(first.std(), 10)
                for _ in range(10):
                    _, _, term, trunc, _ = env.step(env.action_space.sample())
                    if term or trunc:
                        break
                self.assertGreater(np.abs(env.render().astype(int) - first).mean(), 0.05)
                self.assertEqual(env.metadata["render_fps"], round(1 / env.dt))

    def test_rendering_changes_no_number(self):
        a = obspace.make("hopper", space="ours")
        b = obspace.make("hopper", space="ours", render_mode="rgb_array", width=64, height=48)
        oa, _ = a.reset(seed=4)
        ob, _ = b.reset(seed=4)
        rng = np.random.default_rng(0)
        for _ in range(30):
            np.testing.assert_array_equal(oa, ob)
            b.render()
            act = rng.uniform(-1, 1, 3).astype(np.float32)
            oa, ra, ta, _, _ = a.step(act)
            ob, rb, tb, _, _ = b.step(act)
            self.assertEqual(ra, rb)
            if ta:
                break

    def test_no_render_mode_and_bad_arguments(self):
        env = obspace.make("hopper")
        self.assertIsNone(env.render())
        with self.assertRaises(ValueError):
            obspace.make("hopper", render_mode="human")
        with self.assertRaises(ValueError):
            obspace.make("hopper", render_mode="rgb_array", width=4)
        env = obspace.make("hopper", render_mode="rgb_array", camera="nope")
        env.reset(seed=0)
        with self.assertRaisesRegex(ValueError, "camera 'nope' is not in the model"):
            env.render()

    @unittest.skipIf(gymnasium is None, "gymnasium is not importable (scripts/setup.sh installs it into .venv)")
    def test_gymnasium_make_passes_render_mode(self):
        env = gymnasium.make("obspace/Walker2d-v4", render_mode="rgb_array", width=64, height=48)
        env.reset(seed=1)
        self.assertEqual(env.render().shape, (48, 64, 3))


if __name__ == "__main__":
    unittest.main()
