#!/usr/bin/env bash
# Builds the project with sanitizers (ccache) and runs tests under them, at nice 10:
#   tools/sanitize.sh asan [BUILD_DIR]   ASan + UBSan, the whole default test set (-LE slow)
#                                        (BUILD_DIR: build-asan; clang if installed, else gcc)
#   tools/sanitize.sh tsan [BUILD_DIR]   TSan, the threaded parts: recorder, sample queue, split
#                                        writer, launcher, PPO / vectorised-env threads, bag tests
#                                        (BUILD_DIR: build-tsan)
# Any sanitizer report fails the test it happens in (halt_on_error); suppressions for
# third-party code (Open MPI, Fast DDS) are in tools/sanitizers/ with the reason for each.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mode="${1:-}"
case "$mode" in
  asan) sanitize="address,undefined" ;;
  tsan) sanitize="thread" ;;
  *) echo "usage: tools/sanitize.sh asan|tsan [BUILD_DIR]" >&2; exit 2 ;;
esac
build="${2:-$root/build-$mode}"
supp="$root/tools/sanitizers"
if command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
fi
if [[ ! -f "$build/CMakeCache.txt" ]] && command -v clang++ >/dev/null; then
  export CC=clang CXX=clang++
fi
# -O1 with line tables: quicker to build than -O2 -g, stack traces still name file and line;
# the same flags as tools/fuzz.sh, so `tools/sanitize.sh asan build-fuzz` reuses that build.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUSV_SANITIZE="$sanitize" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DUSV_BUILD_BENCHMARKS=OFF >/dev/null

export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
# new_delete_type_mismatch=0: Fast DDS 2.9 deletes every reader's and writer's statistics
# block (StatisticsReaderAncillary, 64 bytes; the writer's, 88) through a unique_ptr to its base
# StatisticsAncillary, which has no virtual destructor (fixed upstream after 2.9: Fast-DDS PR
# #4459), so the first deleted DDS reader or writer of any process stopped it. Clang 14's ASan
# cannot suppress this report by stack or library, so the check is off for every test.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0:new_delete_type_mismatch=0"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
# Open MPI under a sanitizer: no shared-memory transport probing of /dev/shm by other users.
export OMPI_MCA_btl="self,tcp" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

start=$(date +%s)
if [[ "$mode" == asan ]]; then
  nice -n 10 cmake --build "$build" -j2
  built=$(date +%s)
  nice -n 10 ctest --test-dir "$build" -LE slow -j2 --timeout 1800 --output-on-failure
else
  # The recorder's queue and writer threads, the recording processes with their nodes, the
  # launcher's supervisor, the PPO workers and vectorised environments. Every rl unit test
  # (rl.[A-Z]: the PPO runs use threads: 2); rl.data_parallel (Open MPI) is left out.
  tsan_targets=(bag_sample_queue_test bag_split_writer_test bag_record_process_test
                bag_recording_integration_test bag_passthrough_type_test launch_tests
                usv_rl_tests usv usv_chart_node usv_radar_sim_node usv_planner_node
                usv_logger_node)
  nice -n 10 cmake --build "$build" -j2 --target "${tsan_targets[@]}"
  built=$(date +%s)
  nice -n 10 ctest --test-dir "$build" -j2 --timeout 1800 --output-on-failure -LE slow -R \
    '^(bag\.(SampleQueue|SplitWriter|BagRecordProcess|Recorded(Belief)?Demo|PassthroughType)|Launch(er|File)\.|rl\.[A-Z])'
  # The demo graph with every process instrumented (launcher, chart, simulator, planner,
  # logger) and a recorder beside it; respawn off, so a node that TSan stops (exit 66) fails
  # the run instead of being restarted. Then a short PPO run with its two update threads.
  out="$(mktemp -d)"
  recorder=""
  trap '[[ -n "$recorder" ]] && kill "$recorder" 2>/dev/null; rm -rf "$out"' EXIT
  sed '/^ *respawn\(_delay\)\?:/d' "$root/config/launch/demo.yaml" > "$out/demo.yaml"
  domain=$(( 100 + RANDOM % 100 ))
  nice -n 10 "$build/bin/usv" bag record -a -o "$out/bag" --domain "$domain" > "$out/record.log" 2>&1 &
  recorder=$!
  sleep 2
  nice -n 10 "$build/bin/usv" launch "$out/demo.yaml" --domain "$domain" --out "$out/graph" \
    episodes:=30 readers:=2
  kill -INT "$recorder"
  wait "$recorder" || { cat "$out/record.log"; exit 1; }
  recorder=""
  nice -n 10 "$build/bin/usv" bag info "$out/bag"
  nice -n 10 "$build/bin/usv" train --config "$root/config/train/cnn_ppo_zhoushan.yaml" \
    --steps 6000 --threads 2 --out "$out/train"
fi
echo "tools/sanitize.sh $mode: build $(( (built - start) / 60 )) min, tests $(( ($(date +%s) - built) / 60 )) min"
