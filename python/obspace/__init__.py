"""obspace from Python: its tasks and observation spaces as Gymnasium-style
environments, and its results as numpy arrays.

    import obspace
    env = obspace.make("hopper", space="ours")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    env.layout["z"]            # the slice of obs that is the root height
    runs = obspace.load("runs/my-experiment")   # trials, evaluations, episodes, searches

The environments are C++ (obspace's Env: MuJoCo, the task's rules and the
observation channels); this package is a thin layer over it. When the
`gymnasium` package is importable they are `gymnasium.Env` subclasses,
registered as "obspace/Hopper-v4" and so on (`gymnasium.make(id, space=...)`;
through gymnasium's wrappers, obspace's own attributes are on
`env.unwrapped`: `env.unwrapped.layout`).
"""

from __future__ import annotations

import csv
import json
import glob
import os
import re
import subprocess
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from . import _core

__all__ = ["make", "tasks", "Box", "Layout", "ObspaceEnv", "load", "train", "search", "cli", "gymnasium_ids",
           "load_policy", "Policy", "deploy", "read_layout"]

try:  # optional: real gymnasium.Env subclasses and spaces when it is there
    import gymnasium as _gym
    from gymnasium import spaces as _gym_spaces
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _gym_spaces = None


class Box:
    """A box of float32 values, with Gymnasium's Box interface (shape, dtype,
    low, high, sample, seed, contains). Used when gymnasium is not installed."""

    def __init__(self, low, high, shape: Sequence[int], dtype=np.float32, seed: Optional[int] = None):
        self.shape = tuple(int(s) for s in shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed: Optional[int] = None) -> List[Optional[int]]:
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self) -> np.ndarray:
        # Bounded dimensions uniformly, unbounded ones from a normal (as Gymnasium).
        lo, hi = self.low.astype(np.float64), self.high.astype(np.float64)
        out = self._rng.normal(size=self.shape)
        both = np.isfinite(lo) & np.isfinite(hi)
        out[both] = self._rng.uniform(lo[both], hi[both])
        low_only = np.isfinite(lo) & ~np.isfinite(hi)
        out[low_only] = lo[low_only] + self._rng.exponential(size=int(low_only.sum()))
        high_only = ~np.isfinite(lo) & np.isfinite(hi)
        out[high_only] = hi[high_only] - self._rng.exponential(size=int(high_only.sum()))
        return out.astype(self.dtype)

    def contains(self, x) -> bool:
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self) -> str:
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


# Seeds as the CLI takes them: integers in 0..2**53 - 1.
MAX_SEED = 2**53 - 1


def _check_seed(seed, what="seed"):
    """seed as an int (None stays None): TypeError for a wrong type,
    ValueError naming the value when out of 0..MAX_SEED."""
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"{what}={seed!r} must be an int or None, not {type(seed).__name__}")
    if not 0 <= int(seed) <= MAX_SEED:
        raise ValueError(f"{what}={seed!r} must be in 0..{MAX_SEED} (2**53 - 1) or None")
    return int(seed)


def _check_str(value, what, optional=False):
    if (value is None and optional) or isinstance(value, str):
        return value
    raise TypeError(f"{what}={value!r} must be a str{' or None' if optional else ''}, not {type(value).__name__}")


def _box(low, high, shape, seed=None):
    shape = tuple(int(s) for s in shape)
    # Bounds as arrays of the full shape (gymnasium's Box refuses a 0-d array with a shape).
    low = np.broadcast_to(np.asarray(low, np.float32), shape).copy()
    high = np.broadcast_to(np.asarray(high, np.float32), shape).copy()
    if _gym_spaces is not None:
        return _gym_spaces.Box(low=low, high=high, shape=shape, dtype=np.float32, seed=seed)
    return Box(low, high, shape, np.float32, seed)


class Layout:
    """Which offsets of the observation belong to which channel.

    `layout["z"]` is the slice of the current frame's root height,
    `layout.slices("z")` every lag's slice, `layout.entries` the full list
    (name, lag, offset, size, labels, hardware), `layout.labels` one label
    per dimension."""

    def __init__(self, entries: List[Dict[str, Any]]):
        self.entries = entries
        self.labels = [label for e in entries for label in e["labels"]]

    @property
    def names(self) -> List[str]:
        """Channel names of the current frame, in observation order."""
        return [e["name"] for e in self.entries if e["lag"] == 0]

    def slices(self, name: str) -> List[slice]:
        """The slices of channel `name` for every lag (o_t first)."""
        out = [slice(e["offset"], e["offset"] + e["size"]) for e in self.entries if e["name"] == name]
        if not out:
            raise KeyError(f"no channel '{name}' in this observation; channels: {', '.join(self.names)}")
        return out

    def __getitem__(self, name: str) -> slice:
        return self.slices(name)[0]

    def __contains__(self, name: str) -> bool:
        return any(e["name"] == name for e in self.entries)

    def __repr__(self) -> str:
        return "Layout(" + ", ".join(f"{e['name']}@{e['lag']}[{e['offset']}:{e['offset'] + e['size']}]"
                                     for e in self.entries) + ")"


_EnvBase = _gym.Env if _gym is not None else object


class ObspaceEnv(_EnvBase):
    """One obspace environment with the Gymnasium API.

    reset(seed=None, options=None) -> (obs, info); step(action) -> (obs,
    reward, terminated, truncated, info). Observations are float32 arrays
    (one copy per step); `info` has the step's reward terms, x_position,
    x_velocity and `unstable` (MuJoCo became unstable: the episode ended,
    truncated)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 125}
    render_mode = None

    def __init__(self, task: str = "hopper", space: str = "oai", history: int = 0, model: Optional[str] = None,
                 seed: Optional[int] = None, render_mode: Optional[str] = None, width: int = 480, height: int = 360,
                 camera: Optional[str] = None):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode={render_mode!r}: valid are None and 'rgb_array'")
        for name, v in (("width", width), ("height", height)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 16 <= v <= 4096:
                raise ValueError(f"{name}={v!r} must be an int in 16..4096")
        _check_str(camera, "camera", optional=True)
        self.render_mode = render_mode
        self._render_args = (int(width), int(height), camera or "")
        _check_str(task, "task")
        _check_str(space, "space")
        _check_str(model, "model", optional=True)
        if isinstance(history, bool) or not isinstance(history, (int, np.integer)):
            raise TypeError(f"history={history!r} must be an int, not {type(history).__name__}")
        seed = _check_seed(seed)
        self._core = _core.CoreEnv(task, space, int(history), model or "")
        # Unbounded, as Gymnasium's MuJoCo environments; the channels' nominal
        # bounds (what `obspace channels --check` checks) are nominal_low/high.
        self.nominal_low, self.nominal_high = (np.asarray(b, np.float32) for b in self._core.obs_bounds())
        self.observation_space = _box(-np.inf, np.inf, (self._core.obs_dim,), seed)
        self.action_space = _box(self._core.action_low(), self._core.action_high(), (self._core.action_dim,), seed)
        self.layout = Layout(self._core.layout())
        self.task = self._core.task_name
        self.space = self._core.space_text
        self.dt = self._core.dt
        self.metadata = dict(type(self).metadata, render_fps=int(round(1.0 / self.dt)))
        self.max_episode_steps = self._core.max_episode_steps
        self._first_seed = seed
        self._closed = False

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        if seed is None and self._first_seed is not None:
            seed, self._first_seed = self._first_seed, None
        elif seed is not None:
            self._first_seed = None
        seed = _check_seed(seed)
        if _gym is not None:
            super().reset(seed=seed)  # seeds self.np_random as Gymnasium does
        obs = self._core.reset(seed)
        return obs, {}

    def step(self, action):
        if self._closed:
            raise RuntimeError("step() on a closed environment")
        try:
            a = np.asarray(action, dtype=np.float32)
        except (TypeError, ValueError) as e:
            raise TypeError(f"action={action!r} is not an array of numbers ({e})") from None
        return self._core.step(a)

    def close(self):
        self._closed = True

    def render(self):
        """With render_mode="rgb_array": the current state as an (height,
        width, 3) uint8 array (MuJoCo's renderer, headless through OSMesa;
        a camera tracking the robot unless `camera` names one of the
        model's). Without a render mode: None, as Gymnasium's environments."""
        if self.render_mode is None:
            return None
        if self._closed:
            raise RuntimeError("render() on a closed environment")
        return self._core.render(*self._render_args)

    @property
    def unwrapped(self):
        return self

    def set_state(self, qpos, qvel) -> np.ndarray:
        """Gymnasium's MujocoEnv.set_state: puts qpos (nq) and qvel (nv) into the
        simulation (mj_forward) and returns the observation of that state,
        observed as an episode's first (history buffers filled from it)."""
        if self._closed:
            raise RuntimeError("set_state() on a closed environment")
        return self._core.set_state(np.asarray(qpos, np.float64), np.asarray(qvel, np.float64))

    def state_vector(self) -> np.ndarray:
        """qpos and qvel, concatenated (Gymnasium's MujocoEnv.state_vector)."""
        return np.concatenate([self._core.qpos(), self._core.qvel()])

    # MuJoCo state, for checks and plots (copies).
    @property
    def qpos(self) -> np.ndarray:
        return self._core.qpos()

    @property
    def qvel(self) -> np.ndarray:
        return self._core.qvel()

    def __repr__(self) -> str:
        return f"ObspaceEnv(task={self.task!r}, space={self.space!r}, obs_dim={self._core.obs_dim})"


def make(task: str, space: str = "oai", history: int = 0, model: Optional[str] = None,
         seed: Optional[int] = None, render_mode: Optional[str] = None, width: int = 480, height: int = 360,
         camera: Optional[str] = None) -> ObspaceEnv:
    """An environment of `task` (a registered name, a Gymnasium id such as
    "Hopper-v4", a shipped task file such as "ant", or a task file path)
    observing `space` (a preset such as "ours", a channel list
    "q_jt,z,sensor:imu_gyro", with "@h2" history); `history` > 0 overrides
    the space's; `model` replaces the task's MJCF; `seed` seeds the first
    reset and the spaces' sample(); render_mode="rgb_array" makes render()
    return frames of width x height from `camera` (default: tracking)."""
    return ObspaceEnv(task, space, history, model, seed, render_mode, width, height, camera)


def tasks() -> List[tuple]:
    """(name, gym id) of every registered task and shipped task file."""
    return list(_core.tasks())


def gymnasium_ids() -> List[str]:
    """The ids under which the tasks are registered with gymnasium."""
    out = []
    for name, gym_id in _core.tasks():
        out.append("obspace/" + (gym_id if gym_id else name.capitalize() + "-v0"))
    return out


if _gym is not None:
    # With the task's own horizon, so that gymnasium.make wraps them in a
    # TimeLimit and env.spec.max_episode_steps says it (as Gymnasium's MuJoCo
    # tasks); the environment also truncates there by itself.
    for (_name, _gym_id), _id in zip(_core.tasks(), gymnasium_ids()):
        if _id not in _gym.registry:
            _gym.register(id=_id, entry_point="obspace:ObspaceEnv", kwargs={"task": _name},
                          max_episode_steps=_core.CoreEnv(_name, "oai", 0, "").max_episode_steps)


# ---------------------------------------------------------------------------
# Results as arrays, and the CLI from Python.

def cli() -> str:
    """The obspace program: OBSPACE_BIN if set, else the one installed with
    the package (pip install .), else the one this module was built beside."""
    installed = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bin", "obspace")
    path = os.environ.get("OBSPACE_BIN") or (installed if os.path.exists(installed) else _core.cli_path)
    if not path or not os.path.exists(path):
        raise RuntimeError(f"obspace program not found at '{path}'; build it (scripts/setup.sh) or set OBSPACE_BIN")
    return path


def _read_csv(path: str) -> Dict[str, np.ndarray]:
    """A CSV file as a dict of columns: numbers as float arrays (an empty cell,
    e.g. the score of a trial still running, is NaN), the rest as str arrays."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    out: Dict[str, np.ndarray] = {}
    for i, name in enumerate(header):
        col = [r[i] if i < len(r) else "" for r in body]
        try:
            if not any(v != "" for v in col) and col:
                raise ValueError("an empty column is text")
            out[name] = np.array([float(v) if v != "" else np.nan for v in col], dtype=np.float64)
        except ValueError:
            out[name] = np.array(col, dtype=str)
    return out


def _run(args: List[str]) -> str:
    r = subprocess.run([cli()] + args, capture_output=True, text=True)
    if r.returncode != 0:
        msg = (r.stderr.strip().splitlines() or ["exit code %d" % r.returncode])[-1]
        raise RuntimeError(f"obspace {args[0]} failed: {msg}")
    return r.stdout


def _to_pandas(out: Dict[str, Any]) -> Dict[str, Any]:
    try:
        import pandas as pd
    except ImportError:
        raise ImportError("load(..., as_pandas=True) needs pandas (pip install pandas; "
                          "scripts/setup.sh puts it in .venv)") from None
    conv: Dict[str, Any] = {}
    for key, value in out.items():
        if key == "searches":
            conv[key] = {k: pd.DataFrame(v) for k, v in value.items()}
        elif key == "selected":
            conv[key] = pd.DataFrame([dict(job=k, **v) for k, v in value.items()])
        elif isinstance(value, dict) and value and all(isinstance(v, np.ndarray) for v in value.values()):
            conv[key] = pd.DataFrame(value)
        else:
            conv[key] = value
    return conv


def _read_result(path: str) -> Dict[str, Any]:
    """A finished search job's result.yaml (flat `key: value` lines): the
    selected space, its score, the groups added, the task, seed, metric, K."""
    out: Dict[str, Any] = {}
    with open(path) as f:
        for line in f:
            if ":" not in line or line.startswith("#"):
                continue
            k, v = (x.strip() for x in line.split(":", 1))
            if v.startswith("[") and v.endswith("]"):
                out[k] = [x.strip().strip('"') for x in v[1:-1].split(",") if x.strip()]
                continue
            v = v.strip('"')
            try:
                out[k] = int(v) if k in ("seed", "K") else float(v) if k == "score" else v
            except ValueError:
                out[k] = v
    return out


def load(folder: str, as_pandas: bool = False) -> Dict[str, Any]:
    """Reads a results folder into dicts of numpy arrays (with as_pandas=True,
    each table a pandas DataFrame instead).

    An experiment or search folder (with store.sqlite) gives "trials",
    "evaluations" and "episodes" (the CSV export's columns, refreshed from
    the store), "searches": {job folder: search decisions (index, group,
    space, score, accepted, ...)} and "selected": {job folder: the finished
    job's answer: selected_space, score (by its metric), selected_groups,
    task, seed, metric, K}. A training run folder (obspace train)
    gives "episodes", "evaluations", "progress" and "scores"."""
    if not os.path.isdir(folder):
        raise FileNotFoundError(f"no results folder '{folder}'")
    out: Dict[str, Any] = {"folder": folder}
    if os.path.exists(os.path.join(folder, "store.sqlite")):
        _run(["export", folder, "--csv"])
        for name in ("trials", "evaluations", "episodes"):
            path = os.path.join(folder, "csv", name + ".csv")
            out[name] = _read_csv(path) if os.path.exists(path) else {}
        searches, selected = {}, {}
        for path in sorted(glob.glob(os.path.join(folder, "searches", "*", "*", "seed-*", "search.csv"))):
            job = os.path.relpath(os.path.dirname(path), folder)
            searches[job] = _read_csv(path)
            result = os.path.join(os.path.dirname(path), "result.yaml")
            if os.path.exists(result):
                selected[job] = _read_result(result)
        out["searches"] = searches
        out["selected"] = selected
        return _to_pandas(out) if as_pandas else out
    found = False
    for name in ("episodes", "evaluations", "progress"):
        path = os.path.join(folder, name + ".csv")
        if os.path.exists(path):
            out[name] = _read_csv(path)
            found = True
    scores = os.path.join(folder, "scores.yaml")
    if os.path.exists(scores):
        vals = {}
        with open(scores) as f:
            for line in f:
                if ":" in line:
                    k, v = line.split(":", 1)
                    try:
                        vals[k.strip()] = float(v)
                    except ValueError:
                        vals[k.strip()] = v.strip()
        out["scores"] = vals
        found = True
    if not found:
        raise ValueError(f"'{folder}' holds no obspace results (no store.sqlite, episodes.csv or scores.yaml)")
    return _to_pandas(out) if as_pandas else out


def _sets(sets: Optional[Dict[str, Any]]) -> List[str]:
    args: List[str] = []
    for k, v in (sets or {}).items():
        args += ["--set", f"{k}={v}"]
    return args


def train(task: str = "hopper", space: str = "oai", steps: int = 100000, seed: int = 0, sac: str = "sb3",
          run: Optional[str] = None, sets: Optional[Dict[str, Any]] = None,
          critic_space: Optional[str] = None) -> Dict[str, Any]:
    """Trains one SAC agent with the obspace program (a subprocess) and
    returns load(run). `sets` are config overrides, e.g. {"eval_freq": 5000};
    `critic_space` gives the critics their own space (e.g. "gc", the
    privileged state: an asymmetric critic)."""
    if seed is None:
        raise TypeError("seed=None: train needs an int seed in 0..2**53 - 1")
    seed = _check_seed(seed)
    run = run or f"runs/{os.path.basename(str(task)).replace('.yaml', '')}-{space}-s{seed}"
    critic = ["--critic-space", critic_space] if critic_space else []
    _run(["train", "--task", task, "--space", space, "--steps", str(steps), "--seed", str(seed), "--sac", sac,
          "--run", run] + critic + _sets(sets))
    return load(run)


def search(task: str = "inverted_double_pendulum", steps: int = 30000, seeds: int = 1, out: Optional[str] = None,
           sac: str = "paper", metric: str = "all", sets: Optional[Dict[str, Any]] = None,
           extra: Sequence[str] = (), critic_space: Optional[str] = None, fast: bool = False,
           race: Optional[str] = None) -> Dict[str, Any]:
    """Runs the observation-space search (Algorithm 1 with Algorithm 2's
    pruning) with the obspace program and returns load(out), whose
    "searches" hold every decision. `extra` are further CLI flags;
    `critic_space` fixes the critics' space for every candidate; `fast`
    stops losing candidates early with the default race rule, `race` with
    a rule of your own ("0.25:0.1,0.5:0.05", the default: at K/4 stop more
    than 10% behind the incumbent, at K/2 more than 5%; docs/search.md),
    and the decisions
    then carry stopped_at, race_score and race_limit."""
    out = out or f"runs/search-{os.path.basename(str(task)).replace('.yaml', '')}{'-fast' if fast or race else ''}"
    critic = ["--critic-space", critic_space] if critic_space else []
    mode = ["--race", race] if race else (["--fast"] if fast else [])
    _run(["search", "--task", task, "--steps", str(steps), "--seeds", str(seeds), "--sac", sac, "--metric", metric,
          "--out", out] + critic + mode + _sets(sets) + list(extra))
    return load(out)


class Policy:
    """A trained policy loaded without training code (obspace.load_policy).

    predict follows Stable-Baselines3: predict(obs, state=None,
    episode_start=None, deterministic=False) returns (actions, None); one
    observation (obs_dim,) gives one action (act_dim,), a batch (n, obs_dim)
    gives (n, act_dim). Actions are in the actuators' units (ctrlrange), as
    obspace.make's envs take them. Observations are the env's; with
    sensors=True they are raw sensor values as policy.onnx and policy.c take
    them (the same unless the space clips or scales a channel)."""

    def __init__(self, path: str):
        self._core = _core.CorePolicy(_check_str(path, "path"))
        self._rng = np.random.default_rng()
        self.layout: Dict[str, Any] = json.loads(self._core.layout_json())

    obs_dim = property(lambda self: self._core.obs_dim)
    act_dim = property(lambda self: self._core.act_dim)
    dt = property(lambda self: self._core.dt, doc="control period in seconds")
    task = property(lambda self: self._core.task)
    space = property(lambda self: self._core.space)
    labels = property(lambda self: list(self._core.labels))
    action_names = property(lambda self: list(self._core.action_names))

    @property
    def action_space(self) -> "Box":
        return _box(np.array(self._core.action_low, np.float32), np.array(self._core.action_high, np.float32),
                    (self.act_dim,))

    def seed(self, seed: Optional[int] = None) -> None:
        """Seeds the stream of stochastic actions (deterministic=False)."""
        self._rng = np.random.default_rng(seed)

    def predict(self, observation, state=None, episode_start=None, deterministic: bool = False,
                sensors: bool = False):
        obs = np.asarray(observation, dtype=np.float32)
        single = obs.ndim == 1
        batch = obs.reshape(1, -1) if single else obs
        seed = int(self._rng.integers(0, 2**63 - 1)) if not deterministic else 0
        actions = self._core.predict(np.ascontiguousarray(batch), bool(deterministic), seed, bool(sensors))
        return (actions[0] if single else actions), state

    def __repr__(self) -> str:
        return f"Policy(task={self.task!r}, space={self.space!r}, obs_dim={self.obs_dim}, act_dim={self.act_dim})"


def load_policy(path: str) -> Policy:
    """The trained policy of a run folder (obspace train), a trial folder, a
    search folder (its selected space's trained candidate), or a policy file
    (policy.ckpt, checkpoint.ckpt)."""
    return Policy(path)


def read_layout(path: str) -> Dict[str, Any]:
    """A deployment's observation contract as a dict: layout.json, or the
    folder that holds it."""
    path = _check_str(path, "path")
    if os.path.isdir(path):
        path = os.path.join(path, "layout.json")
    with open(path) as f:
        return json.load(f)


def deploy(folder: str, out: Optional[str] = None, name: Optional[str] = None, verify: bool = False,
           episodes: int = 3) -> Dict[str, Any]:
    """Writes folder's policy as policy.onnx, policy.c/.h and layout.json
    (obspace deploy) into out (default <policy folder>/deploy). Returns the
    paths, the layout (a dict) and, with verify, the parity check: the
    largest action difference of the C code and of the ONNX model from
    obspace's own policy, and over how many observations."""
    args = ["deploy", _check_str(folder, "folder")]
    if out:
        args += ["--out", out]
    if name:
        args += ["--name", name]
    if verify:
        args += ["--verify", "--episodes", str(int(episodes))]
    r = subprocess.run([cli()] + args, capture_output=True, text=True)
    lines = r.stdout.strip().splitlines()
    result: Dict[str, Any] = {}
    for line in lines:
        if line.startswith("written: "):
            files = line[len("written: "):].split(", ")
            result.update(onnx=files[0], header=files[1], source=files[2], layout_file=files[3])
        elif line.startswith("parity: "):
            m = re.match(r"parity: c max\|diff\| (\S+?),? onnx max\|diff\| (.+?) over (\d+) observations", line)
            if m is None:  # "not run" on either side
                m = re.match(r"parity: c max\|diff\| (.+?), onnx max\|diff\| (.+?) over (\d+) observations", line)
            num = lambda w: float("nan") if w.startswith("not") else float(w)
            result["parity"] = {"c_max_diff": num(m.group(1)), "onnx_max_diff": num(m.group(2)),
                                "observations": int(m.group(3))}
        elif line.startswith("c: ") or line.startswith("onnx: "):
            key, _, text = line.partition(": ")
            result[key + "_check"] = text
    if r.returncode != 0 and "onnx" not in result:
        msg = (r.stderr.strip().splitlines() or ["exit code %d" % r.returncode])[-1]
        raise RuntimeError(f"obspace deploy failed: {msg}")
    result["layout"] = read_layout(result["layout_file"])
    result["ok"] = r.returncode == 0
    return result
