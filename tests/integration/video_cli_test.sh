#!/usr/bin/env bash
# usv eval --video: an MP4 with a frame per step of each filmed episode, one at its end and
# a second (10 frames at 10 fps) holding it; ffprobe reads the same frame count and size.
# The dstar_lite planner has a belief map, so the frame holds two panels side by side.
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
command -v ffprobe >/dev/null || { echo "ffprobe not installed (tools/install_deps.sh installs ffmpeg)"; exit 77; }

out="$("$bin/usv" eval --planner dstar_lite --scenario "$share/config/scenarios/zhoushan_random.yaml" \
  --episodes 3 --seed 4 --quiet --json "$tmp/run.json" --video "$tmp/run.mp4" --video-episodes 2 2>&1)" ||
  { echo "FAIL: usv eval --video: $out"; exit 1; }
steps="$(python3 -c 'import json,sys; e=json.load(open(sys.argv[1]))["episodes"]; print(sum(x["steps"] + 1 + 10 for x in e[:2]))' "$tmp/run.json")"
# zhoushan: 172x84 cells at 5 px, two panels 8 px apart, a 30 px caption line.
expected="1728,450,$steps"
grep -qF "wrote $tmp/run.mp4 ($steps frames, 1728x450," <<<"$out" || { echo "FAIL: expected $steps frames in: $out"; exit 1; }
probe="$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=width,height,nb_read_frames -of csv=p=0 "$tmp/run.mp4")"
[ "$probe" = "$expected" ] || { echo "FAIL: ffprobe says $probe, expected $expected"; exit 1; }
# A planner without a memory: one panel.
out="$("$bin/usv" eval --planner astar --scenario "$share/config/scenarios/zhoushan_random.yaml" \
  --episodes 1 --seed 4 --quiet --video "$tmp/astar.mp4" 2>&1)" || { echo "FAIL: astar video: $out"; exit 1; }
probe="$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 "$tmp/astar.mp4")"
[ "$probe" = "860,450" ] || { echo "FAIL: astar video is $probe, expected 860,450"; exit 1; }
echo "ok: $steps frames, 1728x450, and a one-panel astar video"
