"""obspace's SAC update against Stable-Baselines3's, update by update.

The same weights, the same minibatch and the same reparameterization noise
go into SB3's SAC.train (its replay buffer's sample and its squashed
Gaussian's draw are replaced by ours; everything else is SB3's own code) and
into obspace's fused learner (obspace._core.CoreSac: UpdateWithNoise); the
losses, the gradients (Adam's first moments after the first step are
(1 - beta1) times the gradient) and the updated weights, target critics and
entropy coefficient must agree, for a fixed and for a learned coefficient.
The fused learner matches the LibTorch backend the same way in C++
(tests/rl/fused_sac_test.cc), so this ties both to SB3.

What differs on purpose: SB3 computes log(1 - tanh(u)^2 + 1e-6), obspace
the exact 2 (log 2 - u - softplus(-2u)); the two part only where the
action saturates (|u| > 5 or so), which these batches avoid and which
test_log_prob_epsilon_is_the_only_formula_difference measures.

Skipped with one line where stable-baselines3 is not importable."""

import unittest
import warnings

import numpy as np

import obspace
from obspace import _core

try:
    import gymnasium
    import stable_baselines3
    import torch
except ImportError:
    stable_baselines3 = None

BETA1 = 0.9


def flat_linears(modules):
    out = []
    for m in modules:
        for layer in m.modules():
            if isinstance(layer, torch.nn.Linear):
                out += [layer.weight.detach().numpy().ravel(), layer.bias.detach().numpy().ravel()]
    return np.concatenate(out).astype(np.float32)


def linears(modules):
    return [layer for m in modules for layer in m.modules() if isinstance(layer, torch.nn.Linear)]


def actor_modules(model):
    return [model.actor.latent_pi, model.actor.mu, model.actor.log_std]


def adam_first_moments(optimizer, layers):
    out = []
    for layer in layers:
        for p in (layer.weight, layer.bias):
            state = optimizer.state.get(p, {})
            out.append(state["exp_avg"].numpy().ravel() if "exp_avg" in state else np.zeros(p.numel(), np.float32))
    return np.concatenate(out)


def close(testcase, got, want, rtol, what):
    got, want = np.asarray(got, np.float64), np.asarray(want, np.float64)
    scale = max(float(np.abs(want).max()), 1e-12)
    err = float(np.abs(got - want).max()) / scale
    testcase.assertLess(err, rtol, f"{what}: max |obspace - sb3| / max |sb3| = {err:.2e}")


@unittest.skipIf(stable_baselines3 is None,
                 "stable-baselines3 is not importable (scripts/setup.sh installs it into .venv)")
class UpdateEquivalence(unittest.TestCase):
    def setUp(self):
        warnings.filterwarnings("ignore", category=DeprecationWarning)
        torch.set_num_threads(1)

    def make_pair(self, ent_coef, hidden=(64, 64), lr=1e-3, gamma=0.99, tau=0.005, batch=64, seed=0):
        from stable_baselines3 import SAC
        from stable_baselines3.common.logger import Logger

        env = gymnasium.make("obspace/Hopper-v4")
        model = SAC("MlpPolicy", env, learning_rate=lr, gamma=gamma, tau=tau, batch_size=batch,
                    ent_coef=ent_coef, learning_starts=0, buffer_size=1000, seed=seed, device="cpu",
                    policy_kwargs={"net_arch": list(hidden)}, verbose=0)
        model.set_logger(Logger(None, []))  # no output; configure() would make an empty /tmp/SB3-* folder
        settings = [("sac.hidden", "[" + ", ".join(str(h) for h in hidden) + "]"), ("sac.learning_rate", repr(lr)),
                    ("sac.gamma", repr(gamma)), ("sac.tau", repr(tau)), ("sac.batch_size", str(batch))]
        if ent_coef != "auto":
            settings.append(("sac.ent_coef", repr(float(ent_coef))))
        ours = _core.CoreSac(11, 3, settings, seed)
        log_alpha = float(model.log_ent_coef.item()) if model.log_ent_coef is not None else float(np.log(ent_coef))
        ours.import_networks(flat_linears(actor_modules(model)), flat_linears(model.critic.q_networks),
                             flat_linears(model.critic_target.q_networks), log_alpha)
        state = ours.export_state()
        np.testing.assert_array_equal(state["actor"], flat_linears(actor_modules(model)))
        return model, ours

    def batch(self, rng, n=64):
        obs = rng.normal(size=(n, 11)).astype(np.float32)
        return {
            "obs": obs,
            "actions": rng.uniform(-1, 1, (n, 3)).astype(np.float32),
            "rewards": rng.normal(size=n).astype(np.float32),
            "next_obs": (obs + 0.1 * rng.normal(size=(n, 11))).astype(np.float32),
            "terminated": (rng.uniform(size=n) < 0.2).astype(np.float32),
            "eps_cur": rng.normal(size=(n, 3)).astype(np.float32),
            "eps_next": rng.normal(size=(n, 3)).astype(np.float32),
        }

    def sb3_update(self, model, b):
        """SB3's own train() on our batch and noise (its first draw is the
        current observations', its second the next observations')."""
        from stable_baselines3.common.type_aliases import ReplayBufferSamples

        t = {k: torch.as_tensor(v) for k, v in b.items()}
        samples = ReplayBufferSamples(t["obs"], t["actions"], t["next_obs"], t["terminated"].reshape(-1, 1),
                                      t["rewards"].reshape(-1, 1))
        model.replay_buffer.sample = lambda batch_size, env=None: samples
        draws = [t["eps_cur"], t["eps_next"]]
        dist = model.actor.action_dist

        def sample():
            eps = draws.pop(0)
            dist.gaussian_actions = dist.distribution.mean + dist.distribution.stddev * eps
            return torch.tanh(dist.gaussian_actions)

        dist.sample = sample
        model.train(gradient_steps=1, batch_size=len(b["rewards"]))
        self.assertEqual(draws, [])
        return dict(model.logger.name_to_value)

    def compare(self, model, ours, stats, logged, k, lr=1e-3):
        """After update k (0 = the first): losses and coefficient to 1e-4;
        the first update's gradients to 1e-4 and its weights to 1e-3 of a
        step where the gradient is well determined (Adam's first step is
        lr * g / (|g| + 1e-8): where |g| is near 1e-8 the summation order of
        either side decides it, so there the two may part by up to a step),
        later updates' Adam moments to 2e-2 and weights within a step per
        update. Target critics follow the critics (Polyak, tau)."""
        state = ours.export_state()
        self.assertAlmostEqual(stats["critic_loss"], logged["train/critic_loss"],
                               delta=1e-4 * abs(logged["train/critic_loss"]) + 1e-6)
        self.assertAlmostEqual(stats["actor_loss"], logged["train/actor_loss"],
                               delta=1e-4 * abs(logged["train/actor_loss"]) + 1e-6)
        self.assertAlmostEqual(stats["alpha"], logged["train/ent_coef"], delta=1e-6)
        nets = [("actor", flat_linears(actor_modules(model)),
                 adam_first_moments(model.actor.optimizer, linears(actor_modules(model)))),
                ("critic", flat_linears(model.critic.q_networks),
                 adam_first_moments(model.critic.optimizer, linears(model.critic.q_networks)))]
        for name, w_sb3, m_sb3 in nets:
            steps = np.abs(state[name] - w_sb3) / lr
            self.assertLess(float(steps.max()), 2.0 * (k + 1), f"{name} weights after update {k}")
            if k == 0:
                close(self, state[name + "_m"] / (1 - BETA1), m_sb3 / (1 - BETA1), 1e-4, f"{name} gradients")
                sure = np.abs(m_sb3) > 1e-3 * np.abs(m_sb3).max()
                self.assertGreater(float(sure.mean()), 0.5)
                self.assertLess(float(steps[sure].max()), 1e-3, f"{name} weights, well-determined entries")
            else:
                close(self, state[name + "_m"], m_sb3, 2e-2, f"{name} Adam moments after update {k}")
        close(self, state["critic_target"], flat_linears(model.critic_target.q_networks), 1e-5, "target critics")
        if model.log_ent_coef is not None:
            self.assertAlmostEqual(float(state["log_alpha"]), float(model.log_ent_coef.item()), delta=1e-6)
            self.assertAlmostEqual(stats["alpha_loss"], logged["train/ent_coef_loss"], delta=1e-5)

    def run_updates(self, ent_coef, updates=3, **kw):
        model, ours = self.make_pair(ent_coef, **kw)
        rng = np.random.default_rng(7)
        for k in range(updates):
            b = self.batch(rng, kw.get("batch", 64))
            logged = self.sb3_update(model, b)
            stats = ours.update(**b)
            self.compare(model, ours, stats, logged, k)
        self.assertEqual(int(ours.export_state()["num_updates"]), updates)

    def test_fixed_entropy_coefficient(self):
        self.run_updates(0.2)

    def test_learned_entropy_coefficient(self):
        self.run_updates("auto")

    def test_parity_network_size(self):
        self.run_updates(0.2, updates=2, hidden=(256, 256), batch=256)

    def test_terminated_does_not_bootstrap(self):
        # Only the terminated rows' targets change when gamma changes.
        model, ours = self.make_pair(0.2, gamma=0.0)
        rng = np.random.default_rng(3)
        b = self.batch(rng)
        b["terminated"][:] = 1.0
        logged = self.sb3_update(model, b)
        stats = ours.update(**b)
        self.compare(model, ours, stats, logged, 0)

    def test_log_prob_epsilon_is_the_only_formula_difference(self):
        # SB3's squashed log-probability against obspace's exact one: equal to
        # 1e-3 for |u| <= 4, apart by more than 4 per dimension from |u| = 10 on,
        # up to -log(1e-6) = 13.8 (SB3's floor).
        from stable_baselines3.common.distributions import TanhBijector

        u = torch.linspace(-12, 12, 241, dtype=torch.float64)
        sb3 = torch.log(1.0 - torch.tanh(u) ** 2 + TanhBijector(1e-6).epsilon)
        exact = 2.0 * (np.log(2.0) - u - torch.nn.functional.softplus(-2.0 * u))
        gap = (sb3 - exact).abs()
        self.assertLess(float(gap[u.abs() <= 4].max()), 1e-3)
        self.assertGreater(float(gap[u.abs() >= 10].min()), 4.0)
        self.assertGreater(float(gap.max()), 8.0)  # at |u| = 12


if __name__ == "__main__":
    unittest.main()
