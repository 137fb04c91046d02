#!/usr/bin/env bash
# Installs every Debian package obspace needs (only what is missing), builds
# obspace in build/ (Release), and runs the main job on a small default:
# a benchmark grid of observation spaces on InvertedDoublePendulum, with its report.
#   scripts/setup.sh            install + build + main job
#   scripts/setup.sh --no-run   install + build only (used by scripts/test.sh)
# Idempotent: a second run installs nothing and rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libmujoco-dev libqhull-dev            # MuJoCo 2.2.2 (its CMake package needs qhull headers)
  libtorch-dev                          # LibTorch (CPU) for the SAC learner
  libopenblas-dev libopenblas0          # fast BLAS (the reference BLAS is 15-30x slower)
  libdnnl-dev                           # oneDNN: the fused engine's default GEMM (AVX-512, AMX, bf16)
  libgoogle-perftools-dev               # tcmalloc
  libyaml-cpp-dev libcli11-dev libsqlite3-dev sqlite3 libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin            # cluster execution (mpirun / srun)
  gnuplot-nox                           # report figures (PNG + SVG)
  chromium                              # headless check that report.html renders
  pybind11-dev python3-dev python3-numpy  # the Python module (python/, import obspace)
  python3-venv python3-torch            # .venv for the Python extras (torch: CPU, for stable-baselines3)
  libosmesa6 ffmpeg                     # headless rendering (OSMesa: no GPU, no display) and video files
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    SUDO=sudo
  fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi

JOBS=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$JOBS"

# `import obspace` for Debian's python3: a .pth file in its site-packages
# naming build/python (the package is built there; no copy to go stale).
if [ -f build/python/obspace/__init__.py ] && [ -x /usr/bin/python3 ]; then
  site=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
  pth="$site/obspace.pth"
  want="$PWD/build/python"
  if [ "$(cat "$pth" 2>/dev/null)" != "$want" ]; then
    SUDO=""
    [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null && SUDO=sudo
    if $SUDO mkdir -p "$site" && echo "$want" | $SUDO tee "$pth" >/dev/null; then
      echo "setup: python3 imports obspace from $want ($pth)"
    else
      echo "setup: could not write $pth; use PYTHONPATH=$want python3" >&2
    fi
  fi
fi

# The Python extras (gymnasium, stable-baselines3, mujoco, pandas,
# onnxruntime: python/requirements.txt) go into .venv, a virtual environment
# over Debian's python3 that also sees its numpy and torch; .venv/bin/python
# imports obspace from build/python as well. Without the package index (an
# offline machine) this step says so and the tests that need them skip.
if [ -f build/python/obspace/__init__.py ] && [ -x /usr/bin/python3 ]; then
  if [ ! -x .venv/bin/python ]; then
    /usr/bin/python3 -m venv --system-site-packages .venv
  fi
  vsite=$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
  echo "$PWD/build/python" > "$vsite/obspace.pth"
  reqs=python/requirements.txt
  stamp=.venv/.obspace-requirements
  if ! cmp -s "$reqs" "$stamp"; then
    # stable-baselines3 without its dependencies (its torch pin does not
    # accept Debian's 1.13.0a0); the rest as pinned, numpy held below 2.
    grep -v '^stable-baselines3' "$reqs" > .venv/requirements-deps.txt
    if .venv/bin/python -m pip install -q -c "$reqs" -r .venv/requirements-deps.txt > .venv/pip.log 2>&1 &&
       .venv/bin/python -m pip install -q --no-deps "$(grep '^stable-baselines3' "$reqs")" >> .venv/pip.log 2>&1; then
      cp "$reqs" "$stamp"
      echo "setup: .venv has the Python extras ($reqs)"
    else
      echo "setup: could not install the Python extras from the package index (offline? pip's words: .venv/pip.log); their tests skip" >&2
    fi
  fi
fi

if [ "${1:-}" != "--no-run" ]; then
  # The main job: a random-policy summary of every task, then the
  # observation-space search (Algorithm 1 with Algorithm 2's pruning) on
  # InvertedDoublePendulum with a short K (a few minutes on 2 cores), ending
  # with the selected space and its report (runs/main-search/report/report.html).
  # Rerunning it resumes from runs/main-search.
  ./build/obspace rollout --episodes 3
  ./build/obspace search --task inverted_double_pendulum --steps 10000 --out runs/main-search
fi
