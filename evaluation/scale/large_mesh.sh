#!/usr/bin/env bash
# One large mesh through the template pipeline (issue 7, item 6a;
# docs/scaling.md): the CGAL man cleaned and Loop-subdivided LOOP times
# (3: 2.24 M triangles), deformed by LME with a shipped session, its occluding
# contours, and an OBJ export. Each step is one process, timed by
# /usr/bin/time -v (wall, peak resident memory); writes OUT/large_mesh.json,
# which the report's reliability section shows. Never part of ./run test.
#   evaluation/scale/large_mesh.sh [LOOP=3] [OUT=reports/scale]
set -euo pipefail
LOOP="${1:-3}" OUT="${2:-reports/scale}"
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
SB="${SB:-$ROOT/build/workbench/cli/sketchbench}"
SESSION="$ROOT/datasets/sessions/man_front_side.json"
[ -x "$SB" ] || { echo "no $SB: ./run build first" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "needs GNU time: sudo apt-get install time" >&2; exit 1; }
mkdir -p "$OUT/large"
W="$OUT/large"

# step NAME COMMAND...: runs it, keeps its JSON (stdout) and /usr/bin/time's figures.
step() {
  local name="$1"
  shift
  /usr/bin/time -v -o "$W/$name.time" "$@" > "$W/$name.json"
}
step build "$SB" convert cgal:man.off "$W/man.ply" --clean --loop "$LOOP"
step deform "$SB" deform --template "$W/man.ply" --session "$SESSION" --method lme --out "$W/deformed.ply"
step contours "$SB" contours "$W/deformed.ply" --view 0,0 --out "$W/contour_curves.json"
step export "$SB" convert "$W/deformed.ply" "$W/deformed.obj"

python3 - "$W" "$OUT/large_mesh.json" <<'EOF'
import json, re, sys, os
w, out = sys.argv[1], sys.argv[2]
def timing(name):
    text = open(os.path.join(w, name + ".time")).read()
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", text).group(1)
    seconds = 0.0
    for part in wall.split(":"):
        seconds = seconds * 60 + float(part)
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1))
    return {"wall_s": round(seconds, 2), "peak_rss_mb": round(rss_kb / 1024.0, 1)}
def result(name):
    with open(os.path.join(w, name + ".json")) as f:
        return json.load(f)
build, deform = result("build"), result("deform")
steps = []
for name in ["build", "deform", "contours", "export"]:
    s = {"step": name}
    s.update(timing(name))
    steps.append(s)
steps[1].update({"setup_ms": deform["setup_ms"], "solve_ms": deform["solve_ms"],
                 "region_vertices": deform["region_vertices"], "handles": deform["handles"]})
steps[2]["curves"] = result("contours")["curves"]
steps[3]["obj_mb"] = round(os.path.getsize(os.path.join(w, "deformed.obj")) / 1e6, 1)
json.dump({"vertices": build["vertices"], "triangles": build["triangles"], "loop": build["loop_steps"],
           "steps": steps}, open(out, "w"), indent=2)
print(open(out).read())
EOF
