#!/usr/bin/env bash
# Builds one libFuzzer target (clang, -DUSV_FUZZ=ON: ASan + UBSan + coverage on every library)
# and runs it for MINUTES on its seed corpus fuzz/corpus/TARGET, at nice 10.
#   tools/fuzz.sh TARGET MINUTES [BUILD_DIR]      (BUILD_DIR: build-fuzz)
#   tools/fuzz.sh list                           (the targets)
# New inputs go to BUILD_DIR/fuzz-corpus/TARGET (the seeds in git stay small); a crash is
# written to BUILD_DIR/fuzz-artifacts/TARGET/ and the script exits non-zero. Replay one with
#   BUILD_DIR/bin/TARGET FILE
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
targets=(fuzz_chart fuzz_scenario fuzz_launch fuzz_planner_config fuzz_train_config
         fuzz_suite_config fuzz_archipelago_config fuzz_experiment fuzz_model_file fuzz_cdr
         fuzz_mcap_reader)
if [[ "${1:-}" == list ]]; then printf '%s\n' "${targets[@]}"; exit 0; fi
if [[ $# -lt 2 || ! " ${targets[*]} " == *" $1 "* || ! "$2" =~ ^[0-9]+$ ]]; then
  echo "usage: tools/fuzz.sh TARGET MINUTES [BUILD_DIR]; TARGET one of: ${targets[*]}" >&2
  exit 2
fi
target="$1" minutes="$2" build="${3:-$root/build-fuzz}"
command -v clang++ >/dev/null || { echo "tools/fuzz.sh: needs clang (apt-get install clang)" >&2; exit 2; }

if command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
fi
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  # -O1 and line tables only: the instrumented build compiles about twice as fast as with
  # -O2 -g, and stack traces still name file and line. tools/sanitize.sh asan uses the same
  # flags, so one build directory serves both.
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DUSV_FUZZ=ON \
    -DUSV_BUILD_BENCHMARKS=OFF >/dev/null
fi
targets_to_build=("$target")
[[ "$target" == fuzz_mcap_reader ]] && targets_to_build+=(fuzz_mcap_make_seeds)
nice -n 10 cmake --build "$build" -j2 --target "${targets_to_build[@]}"

corpus="$build/fuzz-corpus/$target" artifacts="$build/fuzz-artifacts/$target/"
mkdir -p "$corpus" "$artifacts"
seeds="$root/fuzz/corpus/$target"
if [[ "$target" == fuzz_mcap_reader ]]; then
  # MCAP seeds are written by the codec itself, so they follow the format as it changes.
  seeds="$build/fuzz-corpus/mcap-seeds"
  mkdir -p "$seeds" && "$build/bin/fuzz_mcap_make_seeds" "$seeds"
fi
# 2 GB RSS and 512 MB per allocation: a loader that allocates more for a small file is a finding
# (the limits are in README.md, "What is promised and how it is tested").
# The fuzzer's input files go to a folder of this run (fuzz/support/fuzz_support.hpp): the
# fuzzer removes its own when it ends normally, this script the rest after a crash or Ctrl-C.
shm=/tmp
[[ -d /dev/shm ]] && shm=/dev/shm
USV_FUZZ_WORK_DIR="$(mktemp -d "$shm/usv_fuzz_run_XXXXXX")"
export USV_FUZZ_WORK_DIR
trap 'rm -rf "$USV_FUZZ_WORK_DIR"' EXIT
cd "$build"
status=0
nice -n 10 "$build/bin/$target" -max_total_time=$((minutes * 60)) -rss_limit_mb=2048 \
  -malloc_limit_mb=512 -max_len=65536 -timeout=25 -print_final_stats=1 \
  -artifact_prefix="$artifacts" "$corpus" "$seeds" || status=$?
exit "$status"
