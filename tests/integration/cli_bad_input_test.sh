#!/usr/bin/env bash
# Bad input at the command line: each case must exit non-zero with a message that
# names what is wrong, and must not crash (exit codes >= 128 are signals).
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib.sh"  # expect_error, and $fails and $pass at 0


printf 'plugin: teleport\n' > "$tmp/planner.yaml"
printf 'chart: %s/config/charts/zhoushan.yaml\nstart_goal: {mode: fixed, pairs: [{start: [0, 81], goal: [60, 20]}]}\n' "$share" > "$tmp/land.yaml"
printf 'chart: %s/config/charts/zhoushan.yaml\nstart_goal: {mode: fixed, pairs: [{start: [60, 20], goal: [999, 5]}]}\n' "$share" > "$tmp/off.yaml"
printf 'image: none.png\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n' > "$tmp/chart.yaml"
printf 'nodes:\n  - {name: sim, executable: usv_no_such_node}\n' > "$tmp/launch.yaml"
printf 'nodes: [oops\n' > "$tmp/broken.yaml"
printf 'chart: %s/config/charts/kornati.yaml\nknowledge: {mode: known, phantom_land: 2}\n' "$share" > "$tmp/knowledge_key.yaml"
printf 'chart: %s/config/charts/kornati.yaml\nknowledge: {mode: partial, uncharted_islands: 999}\n' "$share" > "$tmp/knowledge_fit.yaml"

expect_error "unknown planner type" 'unknown planner type "teleport"' "$bin/usv" eval --planner teleport
expect_error "a planner file given as the type" "use --planner-config $tmp/planner.yaml" "$bin/usv" eval --planner "$tmp/planner.yaml"
expect_error "unknown plugin in a planner file" 'planner.yaml: plugin: unknown planner type' "$bin/usv" eval --planner-config "$tmp/planner.yaml"
expect_error "start on land" 'start (0, 81) is on land' "$bin/usv" eval --planner astar --scenario "$tmp/land.yaml"
expect_error "goal off the chart" 'goal (999, 5) is off the chart' "$bin/usv" eval --planner astar --scenario "$tmp/off.yaml"
expect_error "missing chart image" 'does not exist' "$bin/usv" eval --planner astar --chart "$tmp/chart.yaml"
expect_error "missing scenario file" 'nothere.yaml: cannot open' "$bin/usv" eval --planner astar --scenario "$tmp/nothere.yaml"
expect_error "several charts for one eval" 'lists 3 charts (for training); usv eval runs one: choose it with --chart' "$bin/usv" eval --planner astar --scenario "$share/config/scenarios/three_charts_random.yaml"
expect_error "bad episode count" '--episodes: must be at least 1' "$bin/usv" eval --planner astar --episodes 0
expect_error "missing node binary" 'node sim: executable "usv_no_such_node" not found' "$bin/usv" launch "$tmp/launch.yaml"
expect_error "malformed launch file" 'broken.yaml: not valid YAML' "$bin/usv" launch "$tmp/broken.yaml"
# Namespaces (several vessels in one domain): not valid ROS 2 names, in a launch file and at a node.
printf 'nodes:\n  - {name: chart, executable: usv_chart_node}\n  - {name: sim2, executable: usv_radar_sim_node, namespace: "/usv//2"}\n' > "$tmp/bad_ns.yaml"
expect_error "launch namespace with //" "bad_ns.yaml: node sim2: nodes[1].namespace: \"/usv//2\" is not a valid ROS 2 namespace: it contains '//'" "$bin/usv" launch "$tmp/bad_ns.yaml"
printf 'nodes:\n  - {name: sim2, executable: usv_radar_sim_node, namespace: usv2}\n' > "$tmp/rel_ns.yaml"
expect_error "launch namespace without /" "rel_ns.yaml: node sim2: nodes[0].namespace: \"usv2\" is not a valid ROS 2 namespace: it must start with '/'" "$bin/usv" launch "$tmp/rel_ns.yaml"
expect_error "node --namespace with a trailing /" "--namespace /usv1/: \"/usv1/\" is not a valid ROS 2 namespace: it ends with '/'" "$bin/usv_planner_node" --planner astar --namespace /usv1/
expect_error "node __ns with a bad character" "__ns:=/usv-1: \"/usv-1\" is not a valid ROS 2 namespace: it contains '-'" "$bin/usv_chart_node" --chart "$share/config/charts/zhoushan.yaml" --ros-args -r __ns:=/usv-1
expect_error "logger --vessels with a bad namespace" "--vessels /usv1,usv2: \"usv2\" is not a valid ROS 2 namespace: it must start with '/'" "$bin/usv_logger_node" --out "$tmp/lg" --vessels /usv1,usv2
expect_error "unknown verb" 'unknown verb "fly"' "$bin/usv" fly
expect_error "chart node with a bad chart" 'does not exist' "$bin/usv_chart_node" --chart "$tmp/chart.yaml" --domain 231
expect_error "bad domain id" 'expected a DDS domain id 0..232' "$bin/usv_chart_node" --chart "$share/config/charts/zhoushan.yaml" --domain 999
expect_error "chart node with a perturbation outside partial mode" 'knowledge_key.yaml: knowledge.phantom_land:' "$bin/usv_chart_node" --scenario "$tmp/knowledge_key.yaml" --domain 231
expect_error "chart node with more islands than the chart has" 'knowledge_fit.yaml: knowledge.uncharted_islands: 999' "$bin/usv_chart_node" --scenario "$tmp/knowledge_fit.yaml" --domain 231
expect_error "simulator with more islands than the chart has" 'knowledge_fit.yaml: knowledge.uncharted_islands: 999' "$bin/usv_radar_sim_node" --scenario "$tmp/knowledge_fit.yaml" --domain 231
expect_error "logger with more islands than the chart has" 'knowledge_fit.yaml: knowledge.uncharted_islands: 999' "$bin/usv_logger_node" --scenario "$tmp/knowledge_fit.yaml" --out "$tmp/logger" --domain 231
expect_error "eval with more islands than the chart has" 'knowledge_fit.yaml: knowledge.uncharted_islands: 999 islands asked for' "$bin/usv" eval --planner astar --scenario "$tmp/knowledge_fit.yaml" --episodes 1
expect_error "knowledge with 2e9 phantom discs (ran on for minutes)" 'knowledge.phantom_land: expected an integer in 0..10000, got 2000000000' "$bin/usv" knowledge --scenario <(printf 'chart: %s/config/charts/kornati.yaml\nknowledge: {mode: partial, phantom_land: 2000000000}\n' "$share") -o "$tmp/k.png"
# A suite's mode that does not fit its second chart fails before any run, naming the suite,
# the mode and the scenario.
printf 'episodes: 1\nscenarios:\n  - %s/config/scenarios/heldout/turku_random.yaml\n  - %s/config/scenarios/heldout/kornati_random.yaml\nknowledge:\n  - {mode: known}\n  - {mode: partial, uncharted_rocks: 10000}\nplanners:\n  astar: %s/config/planners/astar.yaml\n' "$share" "$share" "$share" > "$tmp/suite_fit.yaml"
expect_error "suite with more rocks than fit" "suite_fit.yaml: knowledge[1] on $share/config/scenarios/heldout/turku_random.yaml: knowledge.uncharted_rocks: 10000 rocks asked for" "$bin/usv" suite --config "$tmp/suite_fit.yaml" --out "$tmp/suite_fit"
if compgen -G "$tmp/suite_fit/runs/*.json" > /dev/null; then echo "FAIL: suite with more rocks than fit wrote runs before failing"; fails=$((fails + 1)); else pass=$((pass + 1)); fi
expect_error "chart-generate with 2e9 channels (overflowed, ran on)" 'channels: expected a count of 0 to 10000, got 2000000000' "$bin/usv" chart-generate --seed 1 --channels 2000000000 -o "$tmp/g.yaml"
expect_error "chart-generate with islands wider than the chart (ran for minutes)" 'feature_cells: expected a typical island size of 2 to 140 cells' "$bin/usv" chart-generate --seed 1 --feature-cells 1000000 -o "$tmp/g.yaml"
# Playback times: a rate of 1e-300 overflowed the schedule (everything at once), an offset of
# 1e300 s overflowed to 0 (everything played); now the rate is refused and the offset saturates.
sample="$share/tests/bag/data/sample_none_300_24.mcap"
expect_error "bag play at a rate of 1e-300" '--rate: expected a speed factor from 1e-06 to 1e+06, got 1e-300' "$bin/usv" bag play "$sample" --rate 1e-300 --domain 231
expect_error "bag record with chunks of 100 TB (the whole recording in memory)" '--chunk-size: must be at most 1073741824, got 99999999999999' "$bin/usv" bag record -a -o "$tmp/huge_chunks" --chunk-size 99999999999999 --domain 231
expect_error "bag play with a clock of 1e9 Hz (busy-looped a core)" '--clock-rate: expected a number from 0.1 to 10000, got 1e9' "$bin/usv" bag play "$sample" --clock --clock-rate 1e9 --domain 231
expect_error "bag play with a clock of 0.01 Hz (raised to 0.1 unsaid)" '--clock-rate: expected a number from 0.1 to 10000, got 0.01' "$bin/usv" bag play "$sample" --clock --clock-rate 0.01 --domain 231
expect_error "bag play with a delay of 1e300 s (did not wait at all)" '--delay: expected a number from 0 to 86400, got 1e300' "$bin/usv" bag play "$sample" --delay 1e300 --domain 231
expect_error "bag play with a bad -e (the regex library's words, naming no option)" "-e (: not a regular expression (Mismatched '(' and ')' in regular expression)" "$bin/usv" bag play "$sample" -e '(' --domain 231
expect_error "bag record with a bad -x" "-x [: not a regular expression" "$bin/usv" bag record -a -x '[' -o "$tmp/bad_regex" --domain 231
expect_error "bag play of no topic the file has (0 messages and exit 0 before)" "nothing to play: --topics, -e and -x choose none of the topics of $sample (/usv/cmd, /usv/state)" "$bin/usv" bag play "$sample" --topics /usv/stat -e nothing --domain 231
expect_error "and a warning for each --topics name the file lacks" "warning: --topics /usv/stat: not a topic of $sample" "$bin/usv" bag play "$sample" --topics /usv/stat --domain 231
expect_error "bag play for 1e300 s" '--playback-duration: expected a number from 0 to 1e+09, got 1e300' "$bin/usv" bag play "$sample" --playback-duration 1e300 --domain 231
# rosbag2's -e and -x on what is played: the sample has 16 /usv/state and 8 /usv/cmd messages.
for case in "-e state:16" "-x cmd:16" "-e ^/usv -x state:8" "--topics /usv/cmd -e nothing:8"; do
  played="$(timeout 60 "$bin/usv" bag play "$sample" ${case%%:*} --discovery-settle 0 --no-progress --domain 231 2>&1 | grep -o 'published [0-9]* messages')"
  if [ "$played" = "published ${case##*:} messages" ]; then pass=$((pass + 1)); else
    echo "FAIL: bag play ${case%%:*}: $played, expected ${case##*:}"; fails=$((fails + 1)); fi
done
past_end="$(timeout 60 "$bin/usv" bag play "$sample" --start-offset 10 --discovery-settle 0.1 --domain 231 2>&1 | grep -o 'published [0-9]* messages')"
far_past_end="$(timeout 60 "$bin/usv" bag play "$sample" --start-offset 1e300 --discovery-settle 0.1 --domain 231 2>&1 | grep -o 'published [0-9]* messages')"
if [ -n "$past_end" ] && [ "$past_end" = "$far_past_end" ]; then pass=$((pass + 1)); else
  echo "FAIL: bag play --start-offset 1e300 should play what 10 s past the end plays: "$far_past_end" against "$past_end""; fails=$((fails + 1)); fi
expect_error "eval writing its JSON to a folder (ran every episode, then failed)" "--json: $tmp is a folder; expected a file to write" "$bin/usv" eval --planner astar --episodes 1 --json "$tmp"
printf 'chart: %s/config/charts/zhoushan.yaml\nradar: {range_m: 1e9}\n' "$share" > "$tmp/far_radar.yaml"
expect_error "eval with a radar of 1e9 m (std::bad_alloc)" "far_radar.yaml: radar.range_m: 1e+09 m is 9.80392e+06 cells of 102 m; a radar sees at most 4096 cells each way" "$bin/usv" eval --scenario "$tmp/far_radar.yaml" --planner greedy --episodes 1
expect_error "chart render at 1000 pixels a cell (asked OpenCV for 43 GB)" "--pixels-per-cell: 1000 pixels a cell draws the 172 x 84 cells in 172000 x 84000 pixels; a picture has at most 100000000: 83 a cell at most" "$bin/usv" chart render "$share/config/charts/zhoushan.yaml" -o "$tmp/big.png" --pixels-per-cell 1000
printf 'x' > "$tmp/a_file"
expect_error "launch with --out onto a file (the logger was respawned three times)" "--out: $tmp/a_file is a file; expected a folder" "$bin/usv" launch "$share/config/launch/demo.yaml" --out "$tmp/a_file" --domain 231
expect_error "launch with a grace of 9e18 ms (overflowed: SIGTERM at once)" "--grace-ms: must be at most 86400000, got 9000000000000000000" "$bin/usv" launch "$share/config/launch/demo.yaml" --grace-ms 9000000000000000000 --domain 231
expect_error "eval with more episodes than an int holds (wrapped round)" '--episodes: must be at most 2147483647, got 10000000000' "$bin/usv" eval --planner astar --episodes 10000000000
expect_error "simulator with a step timeout past a day (overflowed the deadline)" '--step-timeout-ms: must be at most 86400000' "$bin/usv_radar_sim_node" --scenario "$share/config/scenarios/kornati_partial.yaml" --step-timeout-ms 9223372036854775807 --domain 231
expect_error "train for 2^63 - 1 steps (the round-up to whole batches overflowed: it trained none and exited 0)" '--steps: must be at most 1000000000000, got 9223372036854775807' "$bin/usv" train --config "$share/config/train/cnn_ppo_zhoushan.yaml" --steps 9223372036854775807 --out "$tmp/train_huge"
expect_error "chart node with neither chart nor scenario" 'give --chart FILE.yaml, --scenario FILE.yaml or both' "$bin/usv_chart_node" --domain 231
expect_error "simulator with an unknown scenario key" 'unknown key' "$bin/usv_radar_sim_node" --scenario <(printf 'chart: x.yaml\nspeed: 9\n')

expect_error "chart make with west east of east" 'west (20) must be less than east (10); a region across the antimeridian is written 179.5/-179.5 or 179.5/180.5' "$bin/usv" chart make --region 20/10/50/51 --cell 100 -o "$tmp/c.yaml"
expect_error "chart make near a pole" 'UTM covers 80°S to 84°N' "$bin/usv" chart make --region 10/20/80/86 --cell 100 -o "$tmp/c.yaml"
expect_error "chart make with a malformed region" '"x" is not a number of degrees' "$bin/usv" chart make --region 10/x/50/51 --cell 100 -o "$tmp/c.yaml"
expect_error "chart make with a huge grid" 'a chart must have 2 to 4096 cells a side (choose a larger cell)' "$bin/usv" chart make --region 0/10/40/50 --cell 10 -o "$tmp/c.yaml"
expect_error "chart make with a huge grid under a huge --max-cells" 'cells; a chart may have at most 67108864 cells' "$bin/usv" chart make --region 15/15.1/43/43.1 --cell 1 --max-cells 2000000000 -o "$tmp/c.yaml"
expect_error "chart make with a cell larger than the region" 'choose a smaller cell' "$bin/usv" chart make --region 10/10.01/50/50.01 --cell 5000 -o "$tmp/c.yaml"
expect_error "chart make with a zero cell" '--cell 0: must be a positive number of metres' "$bin/usv" chart make --region 10/11/50/51 --cell 0 -o "$tmp/c.yaml"
expect_error "chart make with no GMT runs" '--jobs: must be at least 1, got 0' "$bin/usv" chart make --region 10/11/50/51 --cell 500 --jobs 0 -o "$tmp/c.yaml"
expect_error "chart make with 1000 GMT runs at once (60 MB each)" '--jobs: must be at most 64, got 1000' "$bin/usv" chart make --region 10/11/50/51 --cell 500 --jobs 1000 -o "$tmp/c.yaml"
expect_error "chart make with tiles too small" '--tile-pixels: must be at least 16, got 5' "$bin/usv" chart make --region 10/11/50/51 --cell 500 --tile-pixels 5 -o "$tmp/c.yaml"
printf '{"episodes": [{"index": 0}]}' > "$tmp/bad_eval.json"
expect_error "chart render of a file that is not an eval run" 'bad_eval.json: not a usv eval --json file' "$bin/usv" chart render "$share/config/charts/zhoushan.yaml" --eval "$tmp/bad_eval.json" -o "$tmp/r.png"
expect_error "chart render of a missing eval file" 'none.json: not a usv eval --json file: cannot open file' "$bin/usv" chart render "$share/config/charts/zhoushan.yaml" --eval "$tmp/none.json" -o "$tmp/r.png"
expect_error "chart render of a video without a recording" '--video needs --bag' "$bin/usv" chart render "$share/config/charts/zhoushan.yaml" --video "$tmp/v.mp4"
expect_error "chart render of a missing recording" 'none.mcap' "$bin/usv" chart render "$share/config/charts/zhoushan.yaml" --bag "$tmp/none.mcap" -o "$tmp/r.png"
expect_error "chart render of a file that is not a recording" 'bad_eval.json' "$bin/usv" chart render "$share/config/charts/zhoushan.yaml" --bag "$tmp/bad_eval.json" -o "$tmp/r.png"
expect_error "eval video at a frame rate of 0" '--video-fps: 0 is not in (0, 120]' "$bin/usv" eval --planner astar --episodes 1 --video "$tmp/v.mp4" --video-fps 0
printf 'image: %s/config/charts/zhoushan.png\nresolution: 102\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' "$share" > "$tmp/nogeo.yaml"
expect_error "eval --gpx on a chart without a geo block" 'nogeo.yaml: the chart has no geo block' "$bin/usv" eval --planner astar --chart "$tmp/nogeo.yaml" --episodes 1 --gpx "$tmp/p.gpx"
expect_error "chart info of a missing file" 'cannot open file' "$bin/usv" chart info "$tmp/none.yaml"

# Paths the file system refuses, at every verb that takes a folder: a name over NAME_MAX (255
# bytes), a path through a file, a file's path past PATH_MAX (4096 bytes) in a folder within it.
# They escaped as filesystem_error, naming no option.
long="$tmp/$(printf 'd%.0s' $(seq 300))"
deep() {  # deep N: a folder path of N bytes under $tmp, each name within NAME_MAX
  local p="$tmp"
  while [ $(($1 - ${#p})) -gt 201 ]; do p="$p/$(printf 'd%.0s' $(seq 100))"; done
  printf '%s/%s' "$p" "$(printf 'd%.0s' $(seq $(($1 - ${#p} - 1))))"
}
expect_error "logger --out too long a name" "--out $long: cannot create the output folder (File name too long)" "$bin/usv_logger_node" --out "$long"
deep_logger="$(deep 4090)"  # deep_logger/episodes.json: 4104 bytes
expect_error "logger --resume past PATH_MAX" "--out $deep_logger: cannot look up episodes.json to resume (File name too long)" "$bin/usv_logger_node" --out "$deep_logger" --resume
expect_error "train --out too long a name" "output directory '$long' cannot be created: File name too long" "$bin/usv" train --config "$share/config/train/ppo_zhoushan.yaml" --out "$long"
deep_train="$(deep 4073)"  # its write probe fits PATH_MAX, checkpoint.safetensors not
expect_error "train --resume past PATH_MAX" "--resume: the checkpoint '$deep_train/checkpoint.safetensors' cannot be looked up: File name too long" "$bin/usv" train --config "$share/config/train/ppo_zhoushan.yaml" --resume "$deep_train"
expect_error "suite --out too long a name" "--out $long: cannot create the output folder (File name too long)" "$bin/usv" suite --config "$share/config/suites/zero_shot.yaml" --out "$long"
expect_error "suite --out through a file" "--out $tmp/planner.yaml/out: cannot create the output folder (Not a directory)" "$bin/usv" suite --config "$share/config/suites/zero_shot.yaml" --out "$tmp/planner.yaml/out"
expect_error "chart-generate -o in too long a name" "-o $long/c.yaml: cannot create its folder (File name too long)" "$bin/usv" chart-generate --seed 1 -o "$long/c.yaml"
expect_error "bag info of too long a name" "$long: cannot be looked up: File name too long" "$bin/usv" bag info "$long"
expect_error "launch --out empty" '--out: expected a folder, got an empty path' "$bin/usv" launch "$tmp/launch.yaml" --out ""

printf 'chart: %s/config/charts/zhoushan.yaml\nradar: {range_m: 120}\nepisodes: 1\n' "$share" > "$tmp/short_radar.yaml"
out="$(timeout 60 "$bin/usv" eval --planner astar --scenario "$tmp/short_radar.yaml" --quiet 2>&1)"
if [ $? -ne 0 ] || ! grep -qF 'radar range_m 120 is shorter than a diagonal move on cells of 102 m' <<<"$out"; then
  echo "FAIL: a short radar warns and runs:"; echo "$out" | head -5; fails=$((fails + 1))
else
  pass=$((pass + 1))
fi

echo "cli bad input: $pass passed, $fails failed"
[ "$fails" -eq 0 ]
