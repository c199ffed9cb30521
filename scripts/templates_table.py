#!/usr/bin/env python3
"""The README's "Templates on vs off" table: each CAD mesh remeshed with --templates on and off.

    python3 scripts/templates_table.py [--dcquad build/bin/dcquad] [--out DIR] [MESH...]

MESH names are files of ../shared/data/meshes (falls back to data/). Runs with --no-cache, so the
figures are this build's, never a cached result's."""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CAD = ["fandisk.off", "t13_data.stl", "flange.stl", "1002_tray_bottom.STL", "teapot.obj", "counter.unitsmm.STL",
       "cheese.off"]


def mesh_dir():
    shared = os.path.join(ROOT, "..", "shared", "data", "meshes")
    return shared if os.path.isdir(shared) else os.path.join(ROOT, "data")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dcquad", default=os.path.join(ROOT, "build", "bin", "dcquad"))
    ap.add_argument("--out", default=None, help="directory for outputs and reports (default: a temporary one)")
    ap.add_argument("--reuse-reports", action="store_true",
                    help="read the reports already in --out instead of running dcquad (re-print a table)")
    ap.add_argument("meshes", nargs="*", default=CAD)
    args = ap.parse_args()
    out = args.out or tempfile.mkdtemp(prefix="dcquad-templates-")
    os.makedirs(out, exist_ok=True)
    print("| model | templated / matched / submeshes | transferred / instances | RSD on / off | min SJ on / off | "
          "singularities on / off | quads on / off | Hausdorff on / off |")
    print("|---|---|---|---|---|---|---|---|")
    for m in args.meshes:
        base = m.rsplit(".", 1)[0]
        reports = {}
        for mode in ("on", "off"):
            rep = os.path.join(out, f"{base}_{mode}.json")
            if not args.reuse_reports:
                subprocess.run([args.dcquad, "remesh", os.path.join(mesh_dir(), m), os.path.join(out, f"{base}_{mode}.obj"),
                                "--templates", mode, "--threads", "2", "--no-cache", "--report", rep, "--quiet"],
                               check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            try:
                with open(rep) as f:
                    reports[mode] = json.load(f)
            except (OSError, ValueError):
                reports[mode] = None
        if not reports["on"] or not reports["off"]:
            print(f"| {base} | failed (see {out}) |")
            continue
        subs = reports["on"]["submeshes"]
        matched = sum(1 for s in subs if s.get("template"))
        templated = sum(1 for s in subs if str(s.get("method", "")).startswith("template"))
        instances = sum(1 for s in subs if s.get("representative") is not None and s.get("representative") != s.get("id"))
        transferred = sum(1 for s in subs if s.get("method") == "transfer")
        q = {k: reports[k]["quality"] for k in reports}
        both = lambda key, fmt: " / ".join(fmt.format(q[k][key]) for k in ("on", "off"))
        sj = " / ".join("{:.2f}".format(q[k]["scaled_jacobian"]["min"]) for k in ("on", "off"))
        print(f"| {base} | {templated} / {matched} / {len(subs)} | {transferred} / {instances} | "
              f"{both('angle_rsd', '{:.4f}')} | {sj} | {both('singularities', '{}')} | {both('quads', '{}')} | "
              f"{both('hausdorff', '{:.4f}')} |")
    # When and under what load: the quality figures are deterministic, the machine is shared.
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"\nmeasured {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load average {load:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
