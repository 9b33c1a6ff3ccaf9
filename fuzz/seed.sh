#!/usr/bin/env bash
# Fills fuzz/corpus/<target>/ with seed inputs from the repository's own files, so that every
# fuzz target starts from inputs that reach deep into its reader rather than from nothing:
#   parse         tests/fixtures/pddl/**, domains/**/*.atamp, stdlib/std/*.atamp, the book's
#                 `atamp` snippets, and each IPC domain with its first problem (where the corpus
#                 is found: ATAMP_BENCHMARKS, default ../shared/benchmarks beside the checkout)
#   check         each fixture's and IPC domain's domain and first problem as one file, the shipped
#                 domains with their scenes, the stdlib modules and the book's snippets
#   search_string the aliases and a string per engine and heuristic, as `--help-search` lists them
#   plan_file     IPC plans from `atamp plan` on the fixtures, RON plan files from
#                 `atamp run --plan-file` on NAMO (one task, a sequence of three)
#   dataset_part  a two-state NAMO dataset from `atamp datagen`: its part and its manifest
#   model_file    the committed model, domains/namo/results/model.safetensors
# It needs the atamp binary (ATAMP, default target/release/atamp) and builds it when missing;
# libFuzzer adds what it finds to the same folders, which are git-ignored. Running it again
# rewrites the seeds and keeps what fuzzing added.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
ATAMP=${ATAMP:-$root/target/release/atamp}
benchmarks=${ATAMP_BENCHMARKS:-$root/../shared/benchmarks}
corpus=$root/fuzz/corpus
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if [[ ! -x $ATAMP ]]; then
  echo "seed: building $ATAMP" >&2
  cargo build --release --locked --bin atamp
fi
for target in parse check search_string plan_file dataset_part model_file; do
  mkdir -p "$corpus/$target"
done

# One seed file: $1 target, $2 a name (a path, slashes made dashes), standard input its bytes.
seed() {
  cat > "$corpus/$1/seed-${2//\//-}"
}

# The book's ```atamp blocks (every info string), one file each.
awk -v out="$work/book" '
  /^```atamp/ { n++; file = sprintf("%s-%03d.atamp", out, n); inside = 1; next }
  /^```/ && inside { inside = 0; close(file); next }
  inside { print > file }
' "$root"/book/src/*.md "$root"/book/src/*/*.md

# Parser and checker: the language's own files.
for file in tests/fixtures/pddl/*/*.pddl domains/*/*.atamp domains/*/*/*.atamp stdlib/std/*.atamp; do
  [[ -f $file ]] || continue
  seed parse "$file" < "$file"
done
for file in "$work"/book-*.atamp; do
  seed parse "${file##*/}" < "$file"
  seed check "${file##*/}" < "$file"
done
for file in stdlib/std/*.atamp; do
  seed check "$file" < "$file"
done
for folder in tests/fixtures/pddl/*/; do
  cat "$folder"domain.pddl "$folder"p01.pddl | seed check "${folder%/}"
done
for domain in domains/*/; do
  shopt -s nullglob
  files=("$domain"*.atamp)
  shopt -u nullglob
  (( ${#files[@]} )) && cat "${files[@]}" | seed check "${domain%/}"
done
if [[ -d $benchmarks/ipc ]]; then
  for folder in "$benchmarks"/ipc/*/; do
    [[ -f ${folder}domain.pddl && -f ${folder}p01.pddl ]] || continue
    name=ipc-$(basename "$folder")
    seed parse "$name-domain" < "${folder}domain.pddl"
    seed parse "$name-p01" < "${folder}p01.pddl"
    cat "${folder}domain.pddl" "${folder}p01.pddl" | seed check "$name"
  done
else
  echo "seed: no IPC corpus at $benchmarks; the parser and checker start from the repository's files" >&2
fi

# Search strings: the aliases, their expansions, and one string per component.
{
  printf '%s\n' lama-first seq-opt-lmcut gbfs-ff 'astar(lmcut())' 'astar(blind())' \
    'astar(hmax(), cost_type=one)' 'wastar(ff(), w=3, preferred=[ff()], boost=100)' \
    'eager_gbfs([ff(), hadd()], preferred=[ff()])' 'eager_greedy([ff(), goalcount()], preferred=[ff()])' \
    'lazy_gbfs([ff(cost_type=one), lmcount(cost_type=one)], preferred=[ff(cost_type=one), lmcount(cost_type=one)], boost=1000, cost_type=one)' \
    'lazy_greedy([add()], reopen_closed=true)' 'lazy_wastar(lm_count(), w=1.5)' 'eager_wastar(goal_count())' \
    'eager_greedy([ff(), cg()], preferred=[ff()])' 'astar(lmcut(cost_type=plusone))' 'landmark_sum()'
  "$ATAMP" plan --help-search | sed -n 's/^ *= //p'
} > "$work/searches"
n=0
while IFS= read -r line; do
  n=$((n + 1))
  printf '%s' "$line" | seed search_string "$n"
done < "$work/searches"

# Plan files: IPC plans of the fixtures, RON plan files of NAMO.
for folder in tests/fixtures/pddl/*/; do
  name=$(basename "$folder")
  "$ATAMP" plan "$folder"domain.pddl "$folder"p01.pddl --plan-file "$work/$name.plan" >/dev/null 2>&1
  seed plan_file "$name.plan" < "$work/$name.plan"
done
"$ATAMP" run domains/namo --task "(reach b1)" --seed 1 --plan-file "$work/task.ron" >/dev/null 2>&1
seed plan_file namo-task.ron < "$work/task.ron"
"$ATAMP" run domains/namo --sequence 3 --scene-seed 1 --seed 2 --plan-file "$work/sequence.ron" >/dev/null 2>&1
seed plan_file namo-sequence.ron < "$work/sequence.ron"

# A dataset part and its manifest.
"$ATAMP" datagen domains/namo --states 2 --part-size 2 --candidates 1 --out "$work/dataset" >/dev/null 2>&1
seed dataset_part part-00000.ron < "$work/dataset/part-00000.ron"
seed dataset_part dataset.ron < "$work/dataset/dataset.ron"

# The committed model; where python3 is found, also its header alone (no tensors) and a model of
# the smallest architecture (one layer, one head one wide) for the same features, whose headers are
# a larger share of their bytes, so that mutations reach the header's checks more often.
seed model_file namo-model.safetensors < domains/namo/results/model.safetensors
if command -v python3 >/dev/null; then
  python3 - domains/namo/results/model.safetensors "$work" <<'PY'
import json, struct, sys
model, out = sys.argv[1], sys.argv[2]
data = open(model, "rb").read()
length = struct.unpack("<Q", data[:8])[0]
header = json.loads(data[8:8 + length])["__metadata__"]["atamp_estimator"]

def write(path, metadata, tensors):
    table, offset, body = {"__metadata__": {"atamp_estimator": metadata}}, 0, b""
    for name, shape in sorted(tensors.items()):
        count = 1
        for dim in shape:
            count *= dim
        table[name] = {"dtype": "F32", "shape": shape, "data_offsets": [offset, offset + 4 * count]}
        body += struct.pack("<%df" % count, *[0.5] * count)
        offset += 4 * count
    text = json.dumps(table, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 8)
    open(path, "wb").write(struct.pack("<Q", len(text)) + text + body)

write(out + "/header-only.safetensors", header, {})
small = json.loads(header)
small["model"] = {"layers": 1, "conv": {"out_channels": 1, "heads": 1, "concat": True, "beta": False, "root_weight": True}}
small["training"] = None
node = sum(f["width"] for f in small["signature"]["node_features"])
edge = sum(f["width"] for f in small["signature"]["edge_features"])
tensors = {"output.weight": [1, 2], "output.bias": [1],
           "layers.0.lin_skip.weight": [1, node], "layers.0.lin_skip.bias": [1]}
for projection in ["lin_key", "lin_query", "lin_value"]:
    tensors["layers.0.%s.weight" % projection] = [1, node]
    tensors["layers.0.%s.bias" % projection] = [1]
if edge:
    tensors["layers.0.lin_edge.weight"] = [1, edge]
write(out + "/small.safetensors", json.dumps(small), tensors)
PY
  seed model_file header-only.safetensors < "$work/header-only.safetensors"
  seed model_file small.safetensors < "$work/small.safetensors"
fi

for target in parse check search_string plan_file dataset_part model_file; do
  echo "seed: $target: $(find "$corpus/$target" -type f -name 'seed-*' | wc -l) seeds"
done
