#!/usr/bin/env bash
# Compares the two coarse point placements of the Blossom-Quad path (issue 7) at equal target:
# remeshes every mesh of a folder with `dcquad remesh --placement linf` and `--placement isotropic`
# and prints a Markdown table from the job reports: output vertices and quads, angle RSD, N_sp
# (interior vertices of valence != 4), min/mean scaled Jacobian, the triangle fraction left by
# Blossom-Quad before the full-quad split, over all submeshes, as a fraction of the recombined
# polygons (unmatched / (matched pairs + unmatched)) and of the coarse triangles (unmatched /
# coarse triangles), the submeshes that kept the frontal placement, and the Hausdorff distance.
# Then a summary: the meshes under 5 % triangles of the coarse triangles, per placement, the
# reasons the linf runs' submeshes gave for leaving the frontal placement (or its developed map),
# by count over all meshes, and on how many linf has fewer vertices, a lower angle RSD and fewer
# N_sp than isotropic.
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
# Why linf submeshes did not keep the frontal placement (or kept it on the unit-circle map):
# the report's fallback text from "linf placement", digits dropped, for the summary below.
if placement == "linf":
    import re
    with open(path + ".reasons", "w") as out:
        for s in subs:
            why = s.get("fallback") or ""
            at = why.find("linf placement")
            if at >= 0:
                out.write(re.sub(r"[0-9]+", "N", why[at:].split(";")[0]) + "\n")
PY
  done
done | tee "${tmp}/rows.md"

# Summary over the meshes where both placements ran: how many stay under 5 % triangles of the
# coarse triangles before the split, and where linf beats isotropic (issue 7's three criteria).
/usr/bin/python3 - "${tmp}/rows.md" <<'PY'
import sys
rows = {}
for line in open(sys.argv[1]):
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) == 14 and cells[2] == "ok":
        rows.setdefault(cells[0], {})[cells[1]] = cells
both = {m: r for m, r in rows.items() if len(r) == 2}
if not both:
    sys.exit(0)
def num(placement, column):
    return {m: float(r[placement][column]) for m, r in both.items()}
n = len(both)
print()
for placement in ("isotropic", "linf"):
    under = sum(1 for v in num(placement, 12).values() if v < 5.0)
    print("%s: < 5 %% triangles of the coarse triangles on %d/%d meshes" % (placement, under, n))
iso_v, linf_v = num("isotropic", 5), num("linf", 5)
ratios = sorted(linf_v[m] / iso_v[m] for m in both)
wins = lambda col: sum(1 for m in both if num("linf", col)[m] < num("isotropic", col)[m])
import collections, glob
reasons = collections.Counter()
for path in glob.glob(sys.argv[1].rsplit("/", 1)[0] + "/*.linf.json.reasons"):
    reasons.update(line.strip() for line in open(path) if line.strip())
for why, count in reasons.most_common():
    print("linf fallback x %d: %s" % (count, why[:160]))
print("linf vs isotropic: fewer vertices on %d/%d (ratio %.2f-%.2f; the slides predict 0.87), "
      "lower angle RSD on %d/%d, fewer N_sp on %d/%d" % (wins(5), n, ratios[0], ratios[-1], wins(7), n, wins(8), n))
PY
