#!/usr/bin/env bash
# Compares the two coarse point placements of the Blossom-Quad path (issue 7) at equal target:
# remeshes every mesh of a folder with `dcquad remesh --placement linf` and `--placement isotropic`
# and prints a Markdown table from the job reports: output vertices and quads, angle RSD, N_sp
# (interior vertices of valence != 4), min/mean scaled Jacobian, the triangle fraction left by
# Blossom-Quad before the full-quad split, over all submeshes, as a fraction of the recombined
# polygons (unmatched / (matched pairs + unmatched)) and of the coarse triangles (unmatched /
# coarse triangles), the submeshes that kept the frontal placement, and the Hausdorff distance.
# Runs with --no-cache: the result cache would return results of an older build.
# Usage: scripts/placement_table.sh [MESH_DIR] [-- extra dcquad remesh flags]
#   DCQUAD=path/to/dcquad overrides build/bin/dcquad; TIMEOUT=seconds per run (default 600).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mesh_dir="${root}/../shared/data/meshes"
if [[ $# -gt 0 && "$1" != "--" ]]; then mesh_dir="$1"; shift; fi
[[ $# -gt 0 && "$1" == "--" ]] && shift
extra=("$@")
dcquad="${DCQUAD:-${root}/build/bin/dcquad}"
timeout_s="${TIMEOUT:-600}"
tmp="$(mktemp -d)"
trap 'rm -rf "${tmp}"' EXIT

echo "| mesh | placement | status | wall s | linf submeshes | vertices | quads | angle RSD | N_sp | SJ min | SJ mean | tri % of polygons | tri % of coarse triangles | Hausdorff |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for mesh in "${mesh_dir}"/*; do
  case "${mesh,,}" in *.obj|*.off|*.ply|*.stl) ;; *) continue ;; esac
  name="$(basename "${mesh}")"
  for placement in isotropic linf; do
    report="${tmp}/${name}.${placement}.json"
    start=$(date +%s.%N)
    status=ok
    timeout "${timeout_s}" "${dcquad}" remesh "${mesh}" "${tmp}/out.obj" --placement "${placement}" \
      --report "${report}" --no-cache --quiet "${extra[@]}" >/dev/null 2>"${tmp}/stderr" || status="exit $?"
    end=$(date +%s.%N)
    /usr/bin/python3 - "${report}" "${name}" "${placement}" "${status}" "${start}" "${end}" <<'PY'
import json, sys
path, name, placement, status, start, end = sys.argv[1:]
row = [name, placement, status, "%.1f" % (float(end) - float(start))]
try:
    r = json.load(open(path))
except (OSError, ValueError):
    print("| " + " | ".join(row + ["—"] * 10) + " |")
    sys.exit(0)
subs = r["submeshes"]
pairs = sum(s["matched_pairs"] for s in subs)
tris = sum(s["unmatched_triangles"] for s in subs)
coarse = sum(s["coarse_triangles"] for s in subs)
linf = sum(1 for s in subs if s.get("placement") == "linf")
q = r.get("quality") or {}
sj = q.get("scaled_jacobian", {})
h = q.get("hausdorff")
row += ["%d/%d" % (linf, len(subs)), str(q.get("vertices", "—")), str(q.get("quads", "—")),
        "%.4f" % q["angle_rsd"] if "angle_rsd" in q else "—", str(q.get("singularities", "—")),
        "%.3f" % sj["min"] if sj else "—", "%.3f" % sj["mean"] if sj else "—",
        "%.2f" % (100.0 * tris / (pairs + tris)) if pairs + tris else "—",
        "%.2f" % (100.0 * tris / coarse) if coarse else "—",
        "%.5f" % h if h is not None else "—"]
print("| " + " | ".join(row) + " |")
PY
  done
done
