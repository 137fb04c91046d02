"""Cost of rendering against stepping, in one run: frames per second of
env.render() at two sizes and of obspace play --video's encoding, beside
env.step() on the same task (docs/performance.md, "Rendering").

    .venv/bin/python bench/render_bench.py [--task hopper] [--frames 200]
"""
import argparse
import os
import subprocess
import tempfile
import time

import numpy as np

import obspace


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--task", default="hopper")
    ap.add_argument("--frames", type=int, default=200)
    a = ap.parse_args()
    rng = np.random.default_rng(0)
    env = obspace.make(a.task, render_mode="rgb_array")
    env.reset(seed=0)
    t0 = time.perf_counter()
    steps = 0
    while steps < 20000:
        _, _, term, trunc, _ = env.step(rng.uniform(-1, 1, env.action_space.shape).astype(np.float32))
        steps += 1
        if term or trunc:
            env.reset()
    step_ms = (time.perf_counter() - t0) / steps * 1e3
    print(f"{a.task}: env.step {step_ms:.3f} ms")
    for w, h in ((480, 360), (160, 120)):
        env = obspace.make(a.task, render_mode="rgb_array", width=w, height=h)
        env.reset(seed=0)
        env.render()  # the context
        t0 = time.perf_counter()
        for _ in range(a.frames):
            env.render()
        ms = (time.perf_counter() - t0) / a.frames * 1e3
        print(f"{a.task}: render {w}x{h} {ms:.2f} ms per frame ({ms / step_ms:.0f}x a step)")
    # obspace play with and without --video: the encoding's share.
    with tempfile.TemporaryDirectory() as d:
        run = os.path.join(d, "run")
        obspace.train(task=a.task, space="oai", steps=300, run=run,
                      sets={"sac.learning_starts": 100, "sac.hidden": "[16,16]", "eval_freq": 0, "test_episodes": 1})
        times = {}
        for name, extra in (("plain", []), ("mp4 480x360", ["--video", os.path.join(d, "v.mp4")])):
            t0 = time.perf_counter()
            out = subprocess.run([obspace.cli(), "play", "--run", run, "--episodes", "3"] + extra,
                                 capture_output=True, text=True, check=True).stdout
            times[name] = time.perf_counter() - t0
        frames = [l for l in out.splitlines() if l.startswith("video:")][0]
        print(f"{a.task}: play 3 episodes {times['plain']:.2f} s; with --video {times['mp4 480x360']:.2f} s ({frames})")


if __name__ == "__main__":
    main()
