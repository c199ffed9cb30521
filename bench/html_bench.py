#!/usr/bin/env python3
"""HTML report benchmark (issue 12): builds a >= 1.4M-vertex mesh by 1:4 midpoint subdivision of
a real model (no shared mesh is that large; see ../shared/data/MANIFEST.md), remeshes it with
`dcquad remesh --html`, opens the page in headless Chromium and prints the time to
window.dcquadViewer.ready (target < 5 s) and the file size (target < ~30 MB).

  bench/html_bench.py --dcquad build/bin/dcquad [--mesh amo.off] [--min-vertices 1400000] [--workdir DIR]
"""
import argparse, os, subprocess, sys, time

HERE = os.path.dirname(os.path.abspath(__file__))


def read_off(path):
    with open(path, "rb") as f:
        data = f.read()
    if data.startswith(b"OFF BINARY"):  # int32 counts, float32 points, int32 faces; either byte order
        import struct
        pos = data.index(b"\n") + 1
        e = ">" if struct.unpack_from(">i", data, pos)[0] * 12 < len(data) else "<"
        nv, nf, _ = struct.unpack_from(e + "3i", data, pos)
        pos += 12
        flat = struct.unpack_from(f"{e}{3 * nv}f", data, pos)
        verts = [flat[3 * i:3 * i + 3] for i in range(nv)]
        pos += 12 * nv
        faces = []
        for _ in range(nf):
            n = struct.unpack_from(e + "i", data, pos)[0]
            idx = struct.unpack_from(f"{e}{n}i", data, pos + 4)
            pos += 4 + 4 * n  # this writer stores no per-face colour count
            faces += [(idx[0], idx[k], idx[k + 1]) for k in range(1, n - 1)]
        return verts, faces
    tokens = data.decode().split()
    assert tokens[0] == "OFF", "OFF files only"
    nv, nf = int(tokens[1]), int(tokens[2])
    pos = 4
    verts = [tuple(map(float, tokens[pos + 3 * i:pos + 3 * i + 3])) for i in range(nv)]
    pos += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(tokens[pos])
        idx = list(map(int, tokens[pos + 1:pos + 1 + n]))
        pos += 1 + n
        faces += [(idx[0], idx[k], idx[k + 1]) for k in range(1, n - 1)]
    return verts, faces


def subdivide(verts, faces):
    mid = {}
    out = []

    def m(a, b):
        key = (a, b) if a < b else (b, a)
        i = mid.get(key)
        if i is None:
            pa, pb = verts[a], verts[b]
            i = mid[key] = len(verts)
            verts.append(((pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2))
        return i
    for a, b, c in faces:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return verts, out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dcquad", required=True)
    ap.add_argument("--mesh", default=os.path.join(os.environ.get("DCQUAD_MESH_DIR", os.path.join(HERE, "../../shared/data/meshes")), "amo.off"))
    ap.add_argument("--min-vertices", type=int, default=1400000)
    ap.add_argument("--workdir", default="/tmp/dcquad-html-bench")
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    big = os.path.join(args.workdir, f"big_{args.min_vertices}.off")
    if not os.path.exists(big):
        verts, faces = read_off(args.mesh)
        while len(verts) < args.min_vertices:
            verts, faces = subdivide(verts, faces)
        with open(big + ".tmp", "w") as f:
            f.write(f"OFF\n{len(verts)} {len(faces)} 0\n")
            f.write("".join(f"{x:.7g} {y:.7g} {z:.7g}\n" for x, y, z in verts))
            f.write("".join(f"3 {a} {b} {c}\n" for a, b, c in faces))
        os.replace(big + ".tmp", big)
    html = os.path.join(args.workdir, "big.html")
    t0 = time.monotonic()
    subprocess.run([args.dcquad, "remesh", big, os.path.join(args.workdir, "big_q.obj"), "--quiet",
                    "--report", os.path.join(args.workdir, "big.json"), "--html", html], check=True,
                   stdout=subprocess.DEVNULL)
    print(f"remesh + html: {time.monotonic() - t0:.1f} s")
    check = os.path.join(HERE, "..", "tests", "html_report_test.py")
    return subprocess.run([sys.executable, check, html, "--json", os.path.join(args.workdir, "big.json"),
                           "--bench", "--timeout", "120"]).returncode


if __name__ == "__main__":
    sys.exit(main())
