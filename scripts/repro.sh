#!/usr/bin/env bash
# Runs reproduction experiments (experiments/repro/) one after another from a
# binary of their own, so rebuilding for other work never swaps the program
# under a running experiment (pool children start the binary anew for each
# trial). Each experiment's folder is results/repro/<stem>/; a rerun
# continues from what is there (committed stores included). After each
# experiment the store is checkpointed, exported as CSV and reported.
#   scripts/repro.sh [--commit REV] [--jobs N] idp hopper parity ...
#   scripts/repro.sh --snapshot idp hopper ...   (while running: make the
#     store, CSV and report committable without stopping anything)
# The binary is build-repro/<commit>/obspace, built from a clean worktree of
# REV (default HEAD) if missing; the commit is added to each folder's
# binary_commit.txt (one line per binary that trained there, the latest
# last). Start it in the background at low priority, e.g.
#   setsid bash -c 'echo 19 > /proc/self/autogroup; exec nice -n 19 scripts/repro.sh idp' &
set -euo pipefail
cd "$(dirname "$0")/.."
rev=HEAD
jobs=$(nproc 2>/dev/null || echo 2)
snapshot=0
while [ $# -gt 0 ]; do
  case "$1" in
    --commit) rev="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --snapshot) snapshot=1; shift ;;
    -*) echo "repro.sh: unknown option '$1'; valid: --commit REV, --jobs N" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -gt 0 ] || { echo "repro.sh: name at least one experiment of experiments/repro/ ($(cd experiments/repro && ls *.yaml | sed 's/\.yaml//' | tr '\n' ' '))" >&2; exit 2; }
for e in "$@"; do
  [ -f "experiments/repro/$e.yaml" ] || { echo "repro.sh: no experiments/repro/$e.yaml" >&2; exit 2; }
done

# Fold the WAL into the store so the committed file is complete, then the
# CSV export and the report.
# Export and report with this checkout's build when there is one (they read
# the store only; the trials were trained by the binary in binary_commit.txt).
snapshot_of() {
  local out="results/repro/$1" bin="build-repro/$(tail -n 1 "results/repro/$1/binary_commit.txt")/obspace"
  [ -x build/obspace ] && bin=build/obspace
  # A folder of probes alone has no store until its probe stage ends: its
  # report is the probes finished so far.
  if [ -f "$out/store.sqlite" ]; then
    sqlite3 "$out/store.sqlite" "PRAGMA wal_checkpoint(TRUNCATE);" >/dev/null
    "$bin" export "$out" --csv >/dev/null
  fi
  # Committed reports have no clips: their trial folders (and policies) are
  # not committed, so a clip could not be made again from the store.
  local clips=""
  "$bin" report --help 2>&1 | grep -q -- --no-clips && clips=--no-clips
  "$bin" report $clips "$out" >/dev/null || echo "repro.sh: report of $1 failed (see $bin report $out)" >&2
}
if [ "$snapshot" = 1 ]; then
  for e in "$@"; do
    if [ -f "results/repro/$e/store.sqlite" ] || [ -d "results/repro/$e/probes" ]; then
      snapshot_of "$e" && echo "repro.sh: snapshot of $e"
    fi
  done
  exit 0
fi

commit=$(git rev-parse --short "$rev")
bin="build-repro/$commit/obspace"
if [ ! -x "$bin" ]; then
  src="build-repro/$commit/src"
  rm -rf "$src"
  git worktree add --detach "$src" "$commit" >/dev/null
  cmake -S "$src" -B "build-repro/$commit/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "build-repro/$commit/build" --target obspace -j "$jobs"
  cp "build-repro/$commit/build/obspace" "$bin"
  git worktree remove --force "$src"
fi

# The binary must be what its folder says: a copy built in a tree configured
# at another commit (or with local changes) would record that commit in every
# trial's provenance. Binaries of commits before 24e0f20 do not name their
# commit in --version and are not checked.
if ! names=$("$bin" --version 2>&1); then
  echo "repro.sh: $bin does not run ($names)" >&2; exit 2
fi
c12=$(git rev-parse --short=12 "$commit")
case "$names" in
  *"($c12)"*) ;;
  *"($c12+dirty)"*) echo "repro.sh: $bin was built from uncommitted changes ($names); when nothing runs from it, remove build-repro/$commit/obspace and rerun to build it from the commit" >&2; exit 2 ;;
  *"); MuJoCo "*) echo "repro.sh: $bin names itself '$names', not commit $c12; when nothing runs from it, remove build-repro/$commit/obspace and rerun to build it from the commit" >&2; exit 2 ;;
  *) echo "repro.sh: $bin predates binaries that name their commit ('$names'); not checked" ;;
esac

for e in "$@"; do
  out="results/repro/$e"
  mkdir -p "$out"
  # One line per binary that trained here, the latest last (each trial's
  # provenance names its own).
  [ "$(tail -n 1 "$out/binary_commit.txt" 2>/dev/null)" = "$commit" ] || echo "$commit" >> "$out/binary_commit.txt"
  echo "repro.sh: $e with $bin ($(date -u +%FT%TZ))"
  status=0
  "$bin" run "experiments/repro/$e.yaml" --out "$out" --jobs "$jobs" || status=$?
  snapshot_of "$e" || true
  echo "repro.sh: $e ended with status $status ($(date -u +%FT%TZ))"
done
