#!/usr/bin/env bash
# Data-parallel PPO over Open MPI (common/parallel): `mpirun -np 2 usv train` runs two
# ranks whose averaged gradients keep one model; the same seed and rank count give the
# same bytes; one rank under mpirun gives the bytes of a plain run; rank 1 leaves no
# files behind; --resume continues a 2-rank run on 2 ranks, the same way twice, and refuses
# another rank count; a learner without data-parallel training, and an experiment, are refused by name;
# an error on either rank ends both (no hang), naming the rank.
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
command -v mpirun >/dev/null || { echo "SKIP: no mpirun (Debian: openmpi-bin)"; exit 77; }
# Root in CI containers: Open MPI refuses root unless told; more ranks than cores is fine.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
config="$share/config/train/cnn_ppo_zhoushan.yaml"
train() {  # train OUT [mpirun -np N]: 6000 steps of the shipped model's config
  local out="$1"; shift
  TMPDIR="$tmp" "$@" "$bin/usv" train --config "$config" --steps 6000 --out "$out" > "$out.log" 2>&1 \
    || { cat "$out.log"; fail "training into $out failed"; }
}

train "$tmp/np2_a" mpirun -np 2
train "$tmp/np2_b" mpirun -np 2
grep -q "2 ranks" "$tmp/np2_a.log" || { cat "$tmp/np2_a.log"; fail "rank 0 did not say it trains on 2 ranks"; }
cmp -s "$tmp/np2_a/model.safetensors" "$tmp/np2_b/model.safetensors" \
  || fail "two runs with the same seed on 2 ranks gave different models"
python3 - "$tmp/np2_a/summary.json" <<'PY' || fail "summary of the 2-rank run"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["ranks"] == 2, s.get("ranks")
assert s["total_steps"] == 6000, s["total_steps"]
PY
# Each rank ran 2 of the 4 batches: rank 0's metrics have 2 updates.
rows=$(($(wc -l < "$tmp/np2_a/metrics.csv") - 1))
[ "$rows" -eq 2 ] || fail "rank 0 wrote $rows updates, expected 2 (4 batches over 2 ranks)"
leftover=$(ls "$tmp" | grep -c '^usv-train-rank' || true)
[ "$leftover" -eq 0 ] || fail "rank 1 left its scratch folder behind"

train "$tmp/plain"
train "$tmp/np1" mpirun -np 1
cmp -s "$tmp/plain/model.safetensors" "$tmp/np1/model.safetensors" \
  || fail "one rank under mpirun gave another model than a plain run"
cmp -s "$tmp/plain/model.safetensors" "$tmp/np2_a/model.safetensors" \
  && fail "2 ranks gave the model of 1 rank: the second rank's batches were not used"

# --resume on 2 ranks: rank 1 gets rank 0's checkpoint over MPI (its host need not hold the run
# folder), and the run ends only if both ranks' networks are the same bits (checked at the end,
# so a rank that resumed from other weights fails the run). The same checkpoint resumed twice
# gives the same model.
TMPDIR="$tmp" mpirun -np 2 "$bin/usv" train --config "$config" --steps 6000 --checkpoint-every 3000 \
  --out "$tmp/ck" > "$tmp/ck.log" 2>&1 || { cat "$tmp/ck.log"; fail "2-rank run with checkpoints failed"; }
cp -r "$tmp/ck" "$tmp/ck_copy"
for run in ck ck_copy; do
  TMPDIR="$tmp" mpirun -np 2 "$bin/usv" train --config "$config" --steps 12000 --resume "$tmp/$run" \
    > "$tmp/$run.resume.log" 2>&1 || { cat "$tmp/$run.resume.log"; fail "resuming $run on 2 ranks failed"; }
done
python3 - "$tmp/ck/summary.json" "$tmp/ck/metrics.csv" <<'PY' || fail "summary of the resumed 2-rank run"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["ranks"] == 2 and s["resumed_at_step"] == 6000 and s["total_steps"] == 12000, s
rows = open(sys.argv[2]).read().splitlines()[1:]
assert [int(r.split(",")[1]) for r in rows] == [3000, 6000, 9000, 12000], rows  # 2 updates, then 2 more
PY
cmp -s "$tmp/ck/model.safetensors" "$tmp/ck_copy/model.safetensors" \
  || fail "one 2-rank checkpoint resumed twice gave two models"
cmp -s "$tmp/ck/model.safetensors" "$tmp/np2_a/model.safetensors" \
  && fail "the resumed run's model is the 6000-step model: it did not train on"
leftover=$(ls "$tmp" | grep -c '^usv-train-rank' || true)
[ "$leftover" -eq 0 ] || fail "rank 1 left its scratch folder behind after resuming"
# Another rank count than the checkpoint's is refused by name, on every rank, without a hang.
TMPDIR="$tmp" timeout 60 "$bin/usv" train --config "$config" --steps 18000 --resume "$tmp/ck" > "$tmp/ranks.log" 2>&1 \
  && fail "a 2-rank checkpoint resumed as one process was not refused"
grep -qF "is of a run on 2 rank(s); this one has 1: resume it with mpirun -np 2" "$tmp/ranks.log" \
  || { cat "$tmp/ranks.log"; fail "no message naming the ranks"; }
TMPDIR="$tmp" "$bin/usv" train --config "$config" --steps 3000 --checkpoint-every 3000 --out "$tmp/ck1" > /dev/null 2>&1 \
  || fail "one-process run with a checkpoint failed"
TMPDIR="$tmp" timeout 60 mpirun -np 2 "$bin/usv" train --config "$config" --steps 6000 --resume "$tmp/ck1" \
  > "$tmp/ranks1.log" 2>&1
code=$?
[ "$code" -ne 124 ] || { cat "$tmp/ranks1.log"; fail "a refused resume left the run hanging"; }
[ "$code" -ne 0 ] || fail "a one-process checkpoint resumed on 2 ranks was not refused"
grep -qF "is of a run on 1 rank(s); this one has 2: resume it as one process, without mpirun" "$tmp/ranks1.log" \
  || { cat "$tmp/ranks1.log"; fail "no message naming the ranks"; }

TMPDIR="$tmp" mpirun -np 2 "$bin/usv" train --config "$share/config/train/dqn_zhoushan.yaml" --steps 2000 \
  --out "$tmp/dqn" > "$tmp/dqn.log" 2>&1 && fail "DQN over 2 ranks was not refused"
grep -q "only PPO trains data-parallel" "$tmp/dqn.log" || { cat "$tmp/dqn.log"; fail "no message naming the refusal"; }
TMPDIR="$tmp" mpirun -np 2 "$bin/usv" train --experiment "$share/config/experiments/exp5.yaml" \
  --out "$tmp/exp" > "$tmp/exp.log" 2>&1 && fail "an experiment over 2 ranks was not refused"
grep -q "start it without mpirun" "$tmp/exp.log" || { cat "$tmp/exp.log"; fail "no message naming the refusal"; }

# One rank's error ends every rank: before, the other waited in its next all-reduce for ever.
echo "not a folder" > "$tmp/file"
for case in "rank 0:output directory '$tmp/file/out' cannot be created:" \
            "rank 1:data-parallel rank 1: no folder for its scratch files: TMPDIR=$tmp/file"; do
  rank="${case%%:*}" message="${case#*:}"
  if [ "$rank" = "rank 0" ]; then
    TMPDIR="$tmp" timeout 60 mpirun -np 2 "$bin/usv" train --config "$config" --steps 6000 --out "$tmp/file/out" \
      > "$tmp/fail.log" 2>&1
  else  # only the ranks see the bad TMPDIR, not mpirun
    TMPDIR="$tmp" timeout 60 mpirun -np 2 env TMPDIR="$tmp/file" "$bin/usv" train --config "$config" --steps 6000 \
      --out "$tmp/bad_tmpdir" > "$tmp/fail.log" 2>&1
  fi
  code=$?
  [ "$code" -ne 124 ] || { cat "$tmp/fail.log"; fail "an error on $rank left the run hanging"; }
  [ "$code" -ne 0 ] || fail "an error on $rank did not fail the run"
  grep -qF "$message" "$tmp/fail.log" || { cat "$tmp/fail.log"; fail "no message naming the error on $rank"; }
  grep -qF "($rank of 2; ending every rank)" "$tmp/fail.log" || { cat "$tmp/fail.log"; fail "the error does not name $rank"; }
done
echo "PASS"
