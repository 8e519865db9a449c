#!/usr/bin/env bash
# The sharded retrieval-index scale run (issue 7, item 6b; docs/scaling.md):
# N generated models (variants:N) indexed in S shards by GNU parallel, each
# shard the same command line a Slurm array task would run, then merged and
# queried. Writes OUT/scale.json with the figures (and OUT/shards, OUT/all.sbidx).
#   evaluation/scale/sharded_index.sh [N=10000] [SHARDS=20] [OUT=reports/scale] [JOBS=2]
# Views per model are fewer than the default 32 (one circle of 4, 128 px, no
# suggestive contours: silhouettes and occluding contours only) so
# that 10,000 models fit in minutes on 2 cores; pass VIEWS_ARGS to change that.
set -euo pipefail
N="${1:-10000}" SHARDS="${2:-20}" OUT="${3:-reports/scale}" JOBS="${4:-2}"
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
SB="${SB:-$ROOT/build/workbench/cli/sketchbench}"
VIEWS_ARGS="${VIEWS_ARGS:---elevations 15 --azimuths 4 --size 128 --vocabulary 500 --training-models 24 --no-suggestive}"
command -v parallel >/dev/null || { echo "needs GNU parallel: sudo apt-get install parallel" >&2; exit 1; }
[ -x "$SB" ] || { echo "no $SB: ./run build first" >&2; exit 1; }
mkdir -p "$OUT/shards"
rm -f "$OUT"/shards/*.sbidx

# One shard = one independent process; the same line runs as a Slurm array task
# with i = $SLURM_ARRAY_TASK_ID (docs/scaling.md). Every shard trains the same
# vocabulary (from models spread over the whole collection), so shards merge.
start=$(date +%s.%N)
parallel --jobs "$JOBS" --halt now,fail=1 --joblog "$OUT/shards/joblog.tsv" \
  "$SB" index build --dataset "variants:$N" --shard {}/"$SHARDS" $VIEWS_ARGS --out "$OUT/shards/s{}.sbidx" ">" "$OUT/shards/s{}.json" \
  ::: $(seq 0 $((SHARDS - 1)))
built=$(date +%s.%N)
"$SB" index merge "$OUT"/shards/s*.sbidx --out "$OUT/all.sbidx" > "$OUT/merge.json"
merged=$(date +%s.%N)

# Query: a line drawing of the CGAL man from an oblique view, five times (fresh processes).
"$SB" views --mesh cgal:man.off --out "$OUT/query" > /dev/null
for i in 1 2 3 4 5; do "$SB" retrieve --index "$OUT/all.sbidx" --sketch "$OUT/query/view10.png" --top 5 > "$OUT/query$i.json"; done

python3 - "$OUT" "$N" "$SHARDS" "$JOBS" "$start" "$built" "$merged" <<'PY'
import json, os, statistics, sys
out, n, shards, jobs, t0, t1, t2 = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), *map(float, sys.argv[5:8])
q = [json.load(open(f"{out}/query{i}.json")) for i in range(1, 6)]
size = os.path.getsize(f"{out}/all.sbidx")
res = {"models": n, "shards": shards, "parallel_jobs": jobs, "build_s": round(t1 - t0, 1), "models_per_s": round(n / (t1 - t0), 1),
       "merge_s": round(t2 - t1, 1), "index_bytes": size, "bytes_per_model": round(size / n),
       "load_ms_median": statistics.median(x["load_ms"] for x in q), "query_ms_median": statistics.median(x["query_ms"] for x in q),
       "top5": [[r.get("model"), r.get("class"), round(r.get("score", 0), 3)] for r in q[0]["results"]]}
json.dump(res, open(f"{out}/scale.json", "w"), indent=1)
print(json.dumps(res, indent=1))
PY
