#!/usr/bin/env bash
# Our CNN-PPO trainer against a PyTorch CPU implementation of the same networks and
# PPO settings (pytorch_ppo_baseline.py), phase by phase, for Experiment 1
# (config/train/cnn_ppo_zhoushan.yaml), then the implied Experiment 1 wall times beside
# a real `usv train` run. C++ and PyTorch run back to back in each of REPEATS rounds;
# every figure is the median of the rounds (each round: the median of ITERATIONS PPO
# iterations). Installs python3-torch and OpenBLAS (Debian packages) when missing.
#   benchmarks/rl/bench_vs_pytorch.sh [BUILD_DIR] [REPEATS] [ITERATIONS] [TRAIN_CONFIG]
#
# TRAIN_CONFIG (default Experiment 1's) may be any PPO config, e.g. the generalists'
# config/train/generalist_guided.yaml (7 memory and route planes of 15 x 15, stride-2
# convs). Only Experiment 1 is also trained whole for its measured wall time: the
# others' runs take an hour, so their totals are the implied ones.
#
# PyTorch runs with OpenBLAS: Debian's python3-torch is built against the generic BLAS
# interface, and the reference BLAS behind it by default makes its matrix products
# several times slower, which would flatter us. It runs with 2 threads (both cores, as
# our trainer) and with 1, and the ratio uses whichever is faster in each phase: on 2
# busy cores PyTorch's OpenMP threads often wait on each other.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build}"
repeats="${2:-3}"
iterations="${3:-10}"
bin="$build/bin"
default_config="$root/config/train/cnn_ppo_zhoushan.yaml"
config="$(realpath "${4:-$default_config}")"
train_whole=0
[ "$config" = "$(realpath "$default_config")" ] && train_whole=1
python=/usr/bin/python3
openblas=/usr/lib/x86_64-linux-gnu/openblas-openmp

packages=(python3-torch libopenblas0-openmp)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "bench_vs_pytorch: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi
for f in "$bin/bench_ppo_phases" "$bin/usv"; do
  [ -x "$f" ] || { echo "bench_vs_pytorch: $f missing (cmake --build $build --target bench_ppo_phases usv)" >&2; exit 1; }
done

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# field NAME FILE [COLUMN]: the median_ms (2, default) or min_ms (3) column of the row NAME.
field() { awk -v n="$1" -v c="${3:-2}" '$1 == n { print $c }' "$2"; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

for r in $(seq "$repeats"); do
  echo "round $r/$repeats: C++ and PyTorch phases at 2 and 1 threads$([ $train_whole = 1 ] && echo ', usv train (Experiment 1)')" >&2
  "$bin/bench_ppo_phases" "$config" --iterations "$iterations" --threads 2 --dump "$work/dump" > "$work/cpp2.$r"
  "$bin/bench_ppo_phases" "$config" --iterations "$iterations" --threads 1 > "$work/cpp1.$r"
  for t in 2 1; do
    LD_LIBRARY_PATH="$openblas" "$python" "$root/benchmarks/rl/pytorch_ppo_baseline.py" \
      --settings "$work/dump/settings.json" --observations "$work/dump/observations.f32" \
      --check "$work/dump" --iterations "$iterations" --threads "$t" > "$work/torch$t.$r"
  done
  if [ $train_whole = 1 ]; then
    "$bin/usv" train --config "$config" --out "$work/exp1" > /dev/null 2>&1
    "$python" -c 'import json, sys; print(json.load(open(sys.argv[1]))["wall_seconds"])' \
      "$work/exp1/summary.json" > "$work/wall.$r"
    rm -rf "$work/exp1"
  else
    echo 0 > "$work/wall.$r"
  fi
done

# The two sides must have built the same networks (pytorch_ppo_baseline.py --check also
# loads our weights and fails unless it reproduces our outputs).
cpp_params="$(grep '^params' "$work/cpp2.1")"
torch_params="$(grep '^params' "$work/torch2.1")"
if [ "$cpp_params" != "$torch_params" ]; then
  echo "bench_vs_pytorch: parameter counts differ: C++ '$cpp_params', PyTorch '$torch_params'" >&2
  exit 1
fi

med() {  # med NAME PREFIX: median over the rounds of row NAME in PREFIX.<round>
  for r in $(seq "$repeats"); do field "$1" "$work/$2.$r"; done | median
}
low() {  # low NAME PREFIX: the fastest iteration of row NAME over all rounds
  for r in $(seq "$repeats"); do field "$1" "$work/$2.$r" 3; done | sort -g | head -1
}
wall=$(for r in $(seq "$repeats"); do cat "$work/wall.$r"; done | median)
total_steps=$("$python" -c 'import json, sys; print(json.load(open(sys.argv[1]))["total_steps"])' "$work/dump/settings.json")
batch=$(sed -n 's/.* batch=\([0-9]*\).*/\1/p' "$work/cpp2.1")

grep -E '^(shapes|params)' "$work/cpp2.1"
grep '^check' "$work/torch2.1"
grep '^torch' "$work/torch2.1"
echo "medians of $repeats rounds x $iterations PPO iterations; ms per PPO iteration ($batch env steps)"
echo "t = threads; ratio = PyTorch time / ours, at 2 threads each and at each side's faster count"
awk -v c2f="$(med rollout_forward cpp2)" -v c2u="$(med trainer_update cpp2)" \
    -v c2r="$(med trainer_rollout cpp2)" -v ce="$(med env_step cpp2)" \
    -v c1f="$(med rollout_forward cpp1)" -v c1u="$(med trainer_update cpp1)" \
    -v c1r="$(med trainer_rollout cpp1)" \
    -v t2f="$(med rollout_forward torch2)" -v t2u="$(med update torch2)" \
    -v t1f="$(med rollout_forward torch1)" -v t1u="$(med update torch1)" \
    -v steps="$total_steps" -v batch="$batch" -v wall="$wall" -v measured="$train_whole" -v name="$(basename "$config")" '
function min(a, b) { return a < b ? a : b }
function row(name, c2, c1, t2, t1) {
  printf "%-36s %8.1f %8.1f %11.1f %11.1f %9.1fx %9.1fx\n", name, c2, c1, t2, t1, t2 / c2,
    min(t2, t1) / min(c2, c1)
}
BEGIN {
  printf "%-36s %8s %8s %11s %11s %10s %10s\n", "phase (ms per iteration)", "C++ 2t", "C++ 1t",
    "PyTorch 2t", "PyTorch 1t", "ratio 2t", "best/best"
  row("rollout network forward", c2f, c1f, t2f, t1f)
  row("update (epochs x minibatches, Adam)", c2u, c1u, t2u, t1u)
  row("network work per iteration", c2f + c2u, c1f + c1u, t2f + t2u, t1f + t1u)
  # Our env and rollout bookkeeping: the trainer rollout minus its network work.
  env = c2r - c2f; if (env < 0) env = 0
  printf "%-36s %8.1f  (trainer rollout %.1f ms minus its network work; VecEnv::step alone %.2f ms)\n",
    "our env + rollout bookkeeping", env, c2r, ce
  n = int((steps + batch - 1) / batch)
  printf "\n%s: %d env steps = %d PPO iterations\n", name, steps, n
  if (measured == 1) printf "  ours, measured (usv train, 2 threads, wall)        %7.1f s\n", wall
  printf "  ours, implied (trainer rollout + update)           %7.1f s (2t) %7.1f s (1t)\n",
    n * (c2r + c2u) / 1000, n * (c1r + c1u) / 1000
  printf "  PyTorch networks + our env, implied                %7.1f s (2t) %7.1f s (1t)\n",
    n * (t2f + t2u + env) / 1000, n * (t1f + t1u + env) / 1000
  printf "  ratio PyTorch / ours (implied)                     %7.1fx (2t each) %5.1fx (best/best)\n",
    (t2f + t2u + env) / (c2r + c2u), (min(t2f + t2u, t1f + t1u) + env) / min(c2r + c2u, c1r + c1u)
}'
echo
echo "fastest single iteration over all rounds (least disturbed by other load), ms"
awk -v c2f="$(low rollout_forward cpp2)" -v c2u="$(low trainer_update cpp2)" \
    -v c1f="$(low rollout_forward cpp1)" -v c1u="$(low trainer_update cpp1)" \
    -v t2f="$(low rollout_forward torch2)" -v t2u="$(low update torch2)" \
    -v t1f="$(low rollout_forward torch1)" -v t1u="$(low update torch1)" '
function min(a, b) { return a < b ? a : b }
function row(name, c2, c1, t2, t1) {
  printf "%-36s %8.1f %8.1f %11.1f %11.1f %9.1fx %9.1fx\n", name, c2, c1, t2, t1, t2 / c2,
    min(t2, t1) / min(c2, c1)
}
BEGIN {
  printf "%-36s %8s %8s %11s %11s %10s %10s\n", "phase (ms per iteration)", "C++ 2t", "C++ 1t",
    "PyTorch 2t", "PyTorch 1t", "ratio 2t", "best/best"
  row("rollout network forward", c2f, c1f, t2f, t1f)
  row("update (epochs x minibatches, Adam)", c2u, c1u, t2u, t1u)
}'
