#!/usr/bin/env bash
# Trials across processes: 4 shards run by GNU parallel, merged, print what one process prints,
# byte for byte (table and --json summary); a shard killed with SIGKILL mid-run and resumed
# gives the same again.
#   shards_check.sh RINGTOSS SOURCE_DIR
set -uo pipefail
ringtoss=$1
scene=$2/scenes/ring_toss.yaml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v parallel >/dev/null || fail "GNU parallel is not installed (scripts/setup.sh installs it)"

# Ideal grasp and few trials keep this quick; the merge logic is the same for any run.
run="trials 8 --seed 3 --ideal-grasp --threads 1"
"$ringtoss" "$scene" -c "$run" >"$tmp/one.txt" || fail "the single run failed"
"$ringtoss" "$scene" -c "$run --json" >"$tmp/one.json" || fail "the single --json run failed"

parallel --will-cite -q -j2 "$ringtoss" "$scene" -c "$run --shard {}/4 --jsonl $tmp/shard{}.jsonl" \
  ::: 0 1 2 3 >/dev/null || fail "a shard failed"
"$ringtoss" -c "merge $tmp/shard0.jsonl $tmp/shard1.jsonl $tmp/shard2.jsonl $tmp/shard3.jsonl" >"$tmp/merged.txt" ||
  fail "merge failed"
cmp -s "$tmp/one.txt" "$tmp/merged.txt" || fail "merged table differs: $(diff "$tmp/one.txt" "$tmp/merged.txt")"
"$ringtoss" -c "merge $tmp/shard3.jsonl $tmp/shard1.jsonl $tmp/shard0.jsonl $tmp/shard2.jsonl --json" \
  >"$tmp/merged.json" || fail "merge --json failed"
cmp -s "$tmp/one.json" "$tmp/merged.json" || fail "merged JSON differs: $(diff "$tmp/one.json" "$tmp/merged.json")"

# Shard 0 again, killed once its first trial is written, its file then torn mid-line as a kill
# during a write would leave it; --resume cuts the torn line off and runs the rest.
"$ringtoss" "$scene" -c "$run --shard 0/4 --jsonl $tmp/killed.jsonl" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do
  [[ -f $tmp/killed.jsonl && $(wc -l <"$tmp/killed.jsonl") -ge 2 ]] && break
  sleep 0.1
done
{ kill -9 $pid && wait $pid; } 2>/dev/null
lines=$(wc -l <"$tmp/killed.jsonl")
[[ $lines -ge 2 && $lines -lt 3 ]] || fail "expected the kill to leave the run and 1 trial, got $lines lines"
printf '{"type": "trial", "trial": 5, "targ' >>"$tmp/killed.jsonl"
"$ringtoss" "$scene" -c "$run --shard 0/4 --resume $tmp/killed.jsonl" >/dev/null || fail "resume failed"
[[ $(wc -l <"$tmp/killed.jsonl") == 3 ]] || fail "the resumed file has $(wc -l <"$tmp/killed.jsonl") lines, expected 3"
"$ringtoss" -c "merge $tmp/killed.jsonl $tmp/shard1.jsonl $tmp/shard2.jsonl $tmp/shard3.jsonl" >"$tmp/resumed.txt" ||
  fail "merge after resume failed"
cmp -s "$tmp/one.txt" "$tmp/resumed.txt" || fail "merge after resume differs: $(diff "$tmp/one.txt" "$tmp/resumed.txt")"
echo "shards: merged and resumed runs equal the single run"
