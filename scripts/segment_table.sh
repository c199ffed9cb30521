#!/usr/bin/env bash
# Per-model segmentation counts (README "Segmentation"): runs `dcquad segment` on every mesh of
# ../shared/data/meshes (or data/) and prints a Markdown table.
# Usage: bash scripts/segment_table.sh [DCQUAD] [OUTDIR] [segment flags...]
set -euo pipefail
cd "$(dirname "$0")/.."
dcquad=${1:-build/bin/dcquad}; out=${2:-build/segment_table}; shift $(( $# > 2 ? 2 : $# )) || true
meshes=../shared/data/meshes; [ -d "$meshes" ] || meshes=data
mkdir -p "$out"
for m in "$meshes"/*.*; do
  case "$m" in *.obj|*.off|*.ply|*.stl|*.OBJ|*.OFF|*.PLY|*.STL) ;; *) continue ;; esac
  b=$(basename "$m"); b=${b%.*}
  "$dcquad" segment "$m" --out "$out/$b.ply" --report "$out/$b.json" --quiet "$@" 2>"$out/$b.err" ||
    { echo "$b refused: $(head -c 120 "$out/$b.err")"; rm -f "$out/$b.json"; }
done
python3 - "$out" <<'PY'
import glob, json, os, sys
print("| model | faces | method | submeshes | matched (rect/disc/cyl) | repeated groups / instances | misc |")
print("|---|---|---|---|---|---|---|")
for f in sorted(glob.glob(sys.argv[1] + "/*.json")):
    r = json.load(open(f)); s = r["submeshes"]; k = [x["template"] for x in s]
    g = {x["representative"] for x in s if x["representative"] is not None}
    print(f"| {os.path.basename(f)[:-5]} | {r['input']['faces']} | {r['method']['used']} | {len(s)} | "
          f"{sum(t is not None for t in k)} ({k.count('rectangle')}/{k.count('disc')}/{k.count('cylinder')}) | "
          f"{len(g)} / {sum(x['representative'] is not None for x in s)} | {sum(x['class'] == 'misc' for x in s)} |")
PY
