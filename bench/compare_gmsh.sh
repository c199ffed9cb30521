#!/usr/bin/env bash
# Issue 9: Gmsh and dcquad side by side on the CAD models of the data set, at the same quad count,
# in the same run. Gmsh (Debian's 4.8) takes the route its STL-remeshing tutorial (t13) documents:
# classify the triangles into surfaces at a 40° feature angle, create a discrete geometry from
# them, mesh it with Frontal-Delaunay (Mesh.Algorithm 6) and recombine with Blossom full-quad
# (Mesh.RecombinationAlgorithm 3). Its mesh size is calibrated per model: one run at the size that
# tiles the area with the target count, a second at that size rescaled by sqrt(quads / target);
# the second run is the one reported. dcquad is calibrated the same way (its output overshoots
# --target-quads where the isotropic remesher settles below its target edge length): one run at
# the target, then the reported runs at target x target / quads of the first. Both are measured by the same meter, `dcquad metrics --ref INPUT --json` (angle RSD,
# scaled Jacobian, N_sp = interior vertices of valence != 4, Hausdorff / bbox diagonal).
# Gmsh runs on one thread: with -nt 2 this route crashes (SIGSEGV, Gmsh 4.8.4 on Debian 12, every
# model tried); dcquad is shown on one thread and on THREADS threads (default: the machine's cores).
# Usage: bench/compare_gmsh.sh [MESH ...]   (default: the CAD models of ../shared/data/meshes)
#   TARGET=quads (default 20000), THREADS, TIMEOUT=seconds per run (default 600),
#   DCQUAD=path/to/dcquad (default build/bin/dcquad). Needs gmsh: apt-get install -y gmsh (run as
#   root it is installed when missing).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
meshes="${root}/../shared/data/meshes"
[[ -d "${meshes}" ]] || meshes="${root}/data"
target="${TARGET:-20000}"
threads="${THREADS:-$(nproc 2>/dev/null || echo 2)}"
timeout_s="${TIMEOUT:-600}"
dcquad="${DCQUAD:-${root}/build/bin/dcquad}"
[[ -x "${dcquad}" ]] || { echo "compare_gmsh: ${dcquad} not found: build first (scripts/build.sh)" >&2; exit 1; }
if ! command -v gmsh >/dev/null; then
  if [[ "$(id -u)" == 0 ]]; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q gmsh >/dev/null
  else
    echo "compare_gmsh: needs gmsh (apt-get install -y gmsh)" >&2; exit 1
  fi
fi
if [[ $# -gt 0 ]]; then
  inputs=("$@")
else
  inputs=()
  for name in fandisk.off rocker-arm.obj t13_data.stl cheese.off counter.unitsmm.STL 1002_tray_bottom.STL \
              flange.stl cycloidal.ply; do
    [[ -f "${meshes}/${name}" ]] && inputs+=("${meshes}/${name}")
  done
fi
tmp="$(mktemp -d)"
trap 'rm -rf "${tmp}"' EXIT
helper="${root}/bench/compare_gmsh_util.py"

echo "Target ${target} quads; Gmsh on 1 thread, dcquad on 1 and ${threads}; $(gmsh --version 2>&1 | head -1) vs $("${dcquad}" --version | head -1)"
echo
echo "| mesh | tool | status | wall s | quads | quad frac | closed | manifold | angle RSD | SJ min | SJ mean | N_sp | Hausdorff |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for input in "${inputs[@]}"; do
  name="$(basename "${input}")"
  stl="${tmp}/${name%.*}.stl"
  /usr/bin/python3 "${helper}" to-stl "${input}" "${stl}"
  area="$(/usr/bin/python3 "${helper}" area "${stl}")"
  # Gmsh: calibrate, then the reported run.
  size="$(/usr/bin/python3 -c "import math; print(math.sqrt(${area} / ${target}))")"
  status=ok
  for pass in 1 2; do
    cat > "${tmp}/run.geo" <<GEO
Merge "${stl}";
ClassifySurfaces{40 * Pi / 180, 1, 1, Pi};
CreateGeometry;
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 3;
Mesh.MeshSizeMin = ${size};
Mesh.MeshSizeMax = ${size};
GEO
    rm -f "${tmp}/gmsh.msh"
    start=$(date +%s.%N)
    status=ok
    timeout "${timeout_s}" gmsh "${tmp}/run.geo" -2 -format msh22 -nt 1 -o "${tmp}/gmsh.msh" \
      >"${tmp}/gmsh.log" 2>&1 || status="exit $?"
    end=$(date +%s.%N)
    [[ "${status}" == ok ]] || break
    if ! quads="$(/usr/bin/python3 "${helper}" msh-to-obj "${tmp}/gmsh.msh" "${tmp}/gmsh.obj" 2>"${tmp}/convert.err")"; then
      status="$(tail -1 "${tmp}/convert.err" | tr '|' ' ')"
      break
    fi
    [[ "${quads}" -gt 0 ]] || { status="no quads"; break; }
    size="$(/usr/bin/python3 -c "import math; print(${size} * math.sqrt(${quads} / ${target}))")"
  done
  if [[ "${status}" == ok ]]; then
    "${dcquad}" metrics "${tmp}/gmsh.obj" --ref "${input}" --json >"${tmp}/gmsh.json" 2>"${tmp}/metrics.err" ||
      status="metrics refused: $(head -c 120 "${tmp}/metrics.err" | tr '\n|' '  ')"
  fi
  /usr/bin/python3 "${helper}" row "${name}" "gmsh 1T frontal+blossom" "${status}" "${start}" "${end}" "${tmp}/gmsh.json"
  # dcquad: calibrate, then the reported runs on one thread and on all
  asked="${target}"
  if timeout "${timeout_s}" "${dcquad}" remesh "${input}" "${tmp}/dcquad.obj" --target-quads "${target}" \
       --threads "${threads}" --quiet >/dev/null 2>"${tmp}/dcquad.err"; then
    first="$("${dcquad}" metrics "${tmp}/dcquad.obj" --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["quads"])')"
    asked="$(/usr/bin/python3 -c "print(max(1, round(${target} * ${target} / max(${first}, 1))))")"
  fi
  for t in 1 "${threads}"; do
    status=ok
    start=$(date +%s.%N)
    timeout "${timeout_s}" "${dcquad}" remesh "${input}" "${tmp}/dcquad.obj" --target-quads "${asked}" \
      --threads "${t}" --quiet >/dev/null 2>"${tmp}/dcquad.err" || status="exit $?"
    end=$(date +%s.%N)
    if [[ "${status}" == ok ]]; then
      "${dcquad}" metrics "${tmp}/dcquad.obj" --ref "${input}" --json >"${tmp}/dcquad.json" 2>/dev/null ||
        status="metrics failed"
    fi
    /usr/bin/python3 "${helper}" row "${name}" "dcquad ${t}T" "${status}" "${start}" "${end}" "${tmp}/dcquad.json"
    [[ "${threads}" == 1 ]] && break
  done
done
