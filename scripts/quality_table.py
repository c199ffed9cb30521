#!/usr/bin/env python3
"""Remeshes every mesh of a folder with build/bin/dcquad and prints a Markdown table of the job
reports' quality figures (the definitions of ../shared/notes/peers.md), for comparison with the
peers. Usage: scripts/quality_table.py [MESH_DIR] [-- extra dcquad remesh flags]"""
import json
import os
import subprocess
import sys
import tempfile
import time

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
args = sys.argv[1:]
extra = []
if "--" in args:
    extra = args[args.index("--") + 1:]
    args = args[:args.index("--")]
mesh_dir = args[0] if args else os.path.join(root, "..", "shared", "data", "meshes")
if not os.path.isdir(mesh_dir):
    mesh_dir = os.path.join(root, "data")
binary = os.path.join(root, "build", "bin", "dcquad")

print("| mesh | status | wall s | quads | quad frac | closed | manifold | angle RSD | SJ min | SJ mean | "
      "SJ<0 % | N_sp | Hausdorff |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
with tempfile.TemporaryDirectory() as tmp:
    for name in sorted(os.listdir(mesh_dir)):
        if not name.lower().endswith((".obj", ".off", ".ply", ".stl")):
            continue
        out = os.path.join(tmp, name + ".obj")
        report = os.path.join(tmp, name + ".json")
        start = time.time()
        run = subprocess.run([binary, "remesh", os.path.join(mesh_dir, name), out, "--quiet", "--report", report]
                             + extra, capture_output=True, text=True)
        wall = time.time() - start
        if run.returncode != 0:
            reason = run.stderr.strip().splitlines()[-1] if run.stderr.strip() else "exit %d" % run.returncode
            print("| %s | refused (exit %d): %s | %.2f |" % (name, run.returncode, reason.replace("|", "/")[:90], wall)
                  + " |" * 10)
            continue
        q = json.load(open(report))["quality"]
        print("| %s | ok | %.2f | %d | %.3g | %s | %s | %.3g | %.3g | %.3g | %.2f | %d | %.3g |" % (
            name, wall, q["quads"], q["quad_fraction"], "yes" if q["closed"] else "no",
            "yes" if q["manifold"] else "no", q["angle_rsd"], q["scaled_jacobian"]["min"],
            q["scaled_jacobian"]["mean"], 100 * q["sj_below_0"], q["singularities"], q["hausdorff"]))
