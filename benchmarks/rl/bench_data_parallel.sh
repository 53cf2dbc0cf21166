#!/usr/bin/env bash
# Steps per second of data-parallel PPO (common/parallel) at 1 and 2 ranks, same config,
# seed and total steps, back to back; prints both and their ratio.
#   benchmarks/rl/bench_data_parallel.sh [BUILD_DIR] [CONFIG] [STEPS]
# Defaults: build, config/train/generalist_guided.yaml, 65536 steps (16 updates at 1 rank).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-$root/build}/bin"
config="${2:-$root/config/train/generalist_guided.yaml}"
steps="${3:-65536}"
command -v mpirun >/dev/null || { echo "bench_data_parallel: no mpirun (Debian: openmpi-bin)" >&2; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
rate() { python3 -c "import json,sys; print(round(json.load(open(sys.argv[1]))['steps_per_second']))" "$1"; }
"$bin/usv" train --config "$config" --steps "$steps" --threads 1 --out "$work/one" > /dev/null
mpirun -np 2 "$bin/usv" train --config "$config" --steps "$steps" --threads 1 --out "$work/two" > /dev/null
one=$(rate "$work/one/summary.json")
two=$(rate "$work/two/summary.json")
printf 'ranks  steps/s\n1      %s\n2      %s\nratio  %s\n' "$one" "$two" \
  "$(python3 -c "print(f'{$two / $one:.2f}')")"
