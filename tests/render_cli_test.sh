#!/usr/bin/env bash
# `obspace play --video` on every shipped task, headless: an mp4 that
# ffprobe decodes with one frame per control step (reset included), the
# same returns as without --video, --fps, --frames, .webm and .gif, and
# one-line errors (no OpenGL, unknown format or camera).
set -u
BIN="$1"; SRC="$2"
. "$(dirname "$0")/cli_lib.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
command -v ffprobe >/dev/null || { echo "FAIL no ffprobe: scripts/setup.sh installs Debian's ffmpeg"; exit 1; }
small=(--steps 300 --set sac.learning_starts=100 --set "sac.hidden=[16,16]" --set eval_freq=0 --set test_episodes=1)
frames_of() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1" | tr -d ','; }

for task in hopper walker2d half_cheetah inverted_double_pendulum ant strider; do
  "$BIN" train --task "$task" "${small[@]}" --run "$tmp/$task" > "$tmp/$task.log" 2>&1 || { echo "FAIL $task: training: $(tail -1 "$tmp/$task.log")"; fail=1; continue; }
  plain=$("$BIN" play --run "$tmp/$task" --episodes 1 --seed 3 | grep '^episode 0')
  out=$("$BIN" play --run "$tmp/$task" --episodes 1 --seed 3 --video "$tmp/$task.mp4" --width 160 --height 120 2>&1)
  len=$(grep '^episode 0' <<<"$out" | awk '{print $6}')
  got=$(frames_of "$tmp/$task.mp4" 2>/dev/null)
  if [ "$(grep '^episode 0' <<<"$out")" != "$plain" ]; then
    echo "FAIL $task: --video changed the episode: '$plain' vs '$(grep '^episode 0' <<<"$out")'"; fail=1
  elif [ -z "$len" ] || [ "$got" != "$((len + 1))" ]; then
    echo "FAIL $task: $got frames decoded for an episode of $len steps (want $((len + 1))): $out"; fail=1
  else
    echo "ok   $task: $plain; $got frames decode"
  fi
done

# --fps: every second frame of Hopper's 125 per second.
out=$("$BIN" play --run "$tmp/hopper" --episodes 1 --seed 3 --video "$tmp/half.mp4" --fps 62.5 --width 160 --height 120 2>&1)
len=$(grep '^episode 0' <<<"$out" | awk '{print $6}')
want=$(( len / 2 + 1 ))
got=$(frames_of "$tmp/half.mp4")
[ "$got" = "$want" ] && grep -q '62.5 fps' <<<"$out" && echo "ok   --fps ($got frames at 62.5 fps)" || { echo "FAIL --fps: $got frames, want $want: $out"; fail=1; }
# Two episodes, PNG frames, WebM and GIF.
check two-episodes 0 'video: .*two.webm \([0-9]+ frames' -- "$BIN" play --run "$tmp/inverted_double_pendulum" --episodes 2 --video "$tmp/two.webm" --width 96 --height 64 --no-caption
check gif 0 'video: .*clip.gif' -- "$BIN" play --run "$tmp/inverted_double_pendulum" --episodes 1 --video "$tmp/clip.gif" --width 96 --height 64
check png-frames 0 'frames: .*png/frame_00001.png' -- "$BIN" play --run "$tmp/inverted_double_pendulum" --episodes 1 --frames "$tmp/png" --width 96 --height 64
[ "$(ls "$tmp/png" | grep -c '^frame_.*\.png$')" -gt 1 ] && echo "ok   png-count" || { echo "FAIL no PNG frames: $(ls "$tmp/png")"; fail=1; }
# The report: a clip of each space's best seed beside its curves; --no-clips leaves them out.
if "$BIN" search --task inverted_double_pendulum --steps 300 --start q_jt --sac paper --no-prune \
     --set sac.learning_starts=100 --set "sac.hidden=[16,16]" --set test_episodes=1 --out "$tmp/search" > "$tmp/search.log" 2>&1; then
  n=$(grep -o 'data:video/webm;base64,' "$tmp/search/report/report.html" | wc -l)
  [ "$n" -ge 1 ] && [ "$n" = "$(ls "$tmp/search/report/clips" | wc -l)" ] && echo "ok   report-clips ($n clips, one per trained space)" ||
    { echo "FAIL report-clips: $n clips in report.html, clips/: $(ls "$tmp/search/report/clips")"; fail=1; }
  "$BIN" report --no-clips "$tmp/search" > /dev/null
  grep -q '<video' "$tmp/search/report/report.html" && { echo "FAIL --no-clips left a video"; fail=1; } || echo "ok   report-no-clips"
else
  echo "FAIL search for the report clips: $(tail -2 "$tmp/search.log")"; fail=1
fi

# Errors: one line, no video left behind.
check no-gl 1 "no headless OpenGL: OBSPACE_OSMESA_LIBRARY=/nonexistent/libOSMesa.so cannot be loaded" -- env OBSPACE_OSMESA_LIBRARY=/nonexistent/libOSMesa.so "$BIN" play --run "$tmp/hopper" --video "$tmp/nogl.mp4"
one_line_error no-gl-one-line env OBSPACE_OSMESA_LIBRARY=/nonexistent/libOSMesa.so "$BIN" play --run "$tmp/hopper" --video "$tmp/nogl.mp4"
[ ! -e "$tmp/nogl.mp4" ] && echo "ok   no-gl-no-file" || { echo "FAIL a video was left without GL"; fail=1; }
check bad-format 1 "the format is not known by its extension; valid: .mp4, .webm, .gif" -- "$BIN" play --run "$tmp/hopper" --video "$tmp/x.avi"
check bad-camera 1 "camera 'side' is not in the model" -- "$BIN" play --run "$tmp/hopper" --video "$tmp/x.mp4" --camera side
check odd-size 1 "an mp4 needs an even width and height" -- "$BIN" play --run "$tmp/hopper" --video "$tmp/x.mp4" --width 161
check bad-size 1 "width and height must be in 16..4096" -- "$BIN" play --run "$tmp/hopper" --video "$tmp/x.mp4" --width 8
check bad-fps 1 "--fps=-1 must be > 0" -- "$BIN" play --run "$tmp/hopper" --video "$tmp/x.mp4" --fps -1
check video-robustness 1 "--video and --frames record plain episodes" -- "$BIN" play --run "$tmp/hopper" --video "$tmp/x.mp4" --robustness
ls -a "$tmp" | grep -qE '\.tmp-|ffmpeg-' && { echo "FAIL temporary video files left: $(ls -a "$tmp")"; fail=1; } || echo "ok   no-temporary-left"
exit $fail
