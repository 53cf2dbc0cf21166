#!/usr/bin/env bash
# The generalists' training trajectory has not moved (label slow, ~2 min): 4e5 steps of the
# guided generalist's first stage must give the weights the code of Dec 24 gave after D* Lite's
# stop was fixed (042b572) and its open list indexed (265c089). A change to the simulator, the
# observation, D* Lite's route (9f6bba8 moved it in one episode at step 358,767; 042b572 and
# 265c089 moved it again) or the learner fails it. The shipped models/generalist*.safetensors were
# trained again by this code on Dec 24 (README, "Generalisation"; docs/generalisation.md, "Which
# code made the models"), so tools/train_generalists.sh gives their bytes; the Dec 22 code's
# 4e5-step weights, which the models before were grown from, hashed
# ca66606687a228fc2bd3c8c89184e2b77e25f336fd107956be47494704d351a5. Bytes depend on the instruction set, so the test holds
# for the default build on an AVX2 + FMA CPU and is skipped elsewhere. The hash is of the
# tensors (names, shapes, bytes), not of the file's metadata, which names the paths the run
# was given (its config, an init_from model).
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
expected=fb52b4eb86aa8e9c8bc5042ffed3ca756af64391906fb6bd6e5b420c60fb95c7

"$bin/usv" train --config "$share/config/train/generalist_guided.yaml" --steps 400000 \
  --out "$tmp/run" > "$tmp/log" 2>&1 || { echo "FAIL: usv train:"; tail -5 "$tmp/log"; exit 1; }
simd="$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["build"]["simd"])' "$tmp/run/summary.json")"
[ "$simd" = avx2 ] || { echo "skipped: a $simd build (the expected weights are the AVX2 build's)"; exit 77; }
got="$(python3 -c '
import hashlib, json, struct, sys
data = open(sys.argv[1], "rb").read()
n = struct.unpack("<Q", data[:8])[0]
header = json.loads(data[8:8 + n])
header.pop("__metadata__", None)
print(hashlib.sha256(json.dumps(header, sort_keys=True).encode() + data[8 + n:]).hexdigest())
' "$tmp/run/model.safetensors")"
if [ "$got" != "$expected" ]; then
  echo "FAIL: the training trajectory moved: the tensors' sha256 is $got, expected $expected"
  echo "(tools/train_generalists.sh no longer gives the weights of the Dec 24 code)"
  exit 1
fi
echo "ok: 4e5 steps give the Dec 24 weights ($got)"
