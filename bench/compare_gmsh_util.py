#!/usr/bin/env python3
"""Helpers of bench/compare_gmsh.sh (standard library only).
  to-stl IN OUT.stl        OBJ / OFF (ASCII) / PLY (binary little-endian) / STL -> ASCII STL, for Gmsh
  area IN.stl              total triangle area
  msh-to-obj IN.msh OUT    Gmsh MSH 2.2 ASCII surface elements (triangles, quads) -> OBJ with only the
                           referenced nodes; prints the number of quads
  row NAME TOOL STATUS START END METRICS.json   one Markdown row of the comparison table
"""
import json
import math
import struct
import sys


def read(path):
    low = path.lower()
    data = open(path, 'rb').read()
    if low.endswith('.obj'):
        V, F = [], []
        for line in data.decode('latin-1').splitlines():
            t = line.split()
            if not t: continue
            if t[0] == 'v': V.append(tuple(map(float, t[1:4])))
            elif t[0] == 'f':
                idx = [int(x.split('/')[0]) for x in t[1:]]
                idx = [i - 1 if i > 0 else len(V) + i for i in idx]
                F += [(idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1)]
        return V, F
    if low.endswith('.off'):
        tok = data.decode('latin-1').split()
        assert tok[0] == 'OFF', 'binary OFF not supported here'
        nv, nf = int(tok[1]), int(tok[2]); p = 4
        V = [tuple(map(float, tok[p + 3 * i:p + 3 * i + 3])) for i in range(nv)]; p += 3 * nv
        F = []
        for _ in range(nf):
            n = int(tok[p]); idx = list(map(int, tok[p + 1:p + 1 + n])); p += 1 + n
            F += [(idx[0], idx[k], idx[k + 1]) for k in range(1, n - 1)]
        return V, F
    if low.endswith('.ply'):
        end = data.index(b'end_header') + len(b'end_header')
        end = data.index(b'\n', end) + 1
        header = data[:end].decode('latin-1').splitlines()
        fmt = [l.split()[1] for l in header if l.startswith('format')][0]
        elements, cur = [], None
        for l in header:
            t = l.split()
            if t[0] == 'element': cur = [t[1], int(t[2]), []]; elements.append(cur)
            elif t[0] == 'property': cur[2].append(t[1:])
        sizes = {'char': 'b', 'uchar': 'B', 'int8': 'b', 'uint8': 'B', 'short': 'h', 'ushort': 'H', 'int16': 'h',
                 'uint16': 'H', 'int': 'i', 'uint': 'I', 'int32': 'i', 'uint32': 'I', 'float': 'f', 'float32': 'f',
                 'double': 'd', 'float64': 'd'}
        assert fmt == 'binary_little_endian', fmt
        p = end; V, F = [], []
        for name, count, props in elements:
            for _ in range(count):
                vals = {}
                for prop in props:
                    if prop[0] == 'list':
                        cf, vf = '<' + sizes[prop[1]], '<' + sizes[prop[2]]
                        n = struct.unpack_from(cf, data, p)[0]; p += struct.calcsize(cf)
                        vals[prop[3]] = struct.unpack_from('<%d%s' % (n, sizes[prop[2]]), data, p); p += n * struct.calcsize(vf)
                    else:
                        f = '<' + sizes[prop[0]]; vals[prop[1]] = struct.unpack_from(f, data, p)[0]; p += struct.calcsize(f)
                if name == 'vertex': V.append((vals['x'], vals['y'], vals['z']))
                elif name == 'face':
                    idx = vals.get('vertex_indices', vals.get('vertex_index'))
                    F += [(idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1)]
        return V, F
    raise SystemExit('unsupported: ' + path)


def read_stl(path):
    data = open(path, 'rb').read()
    if data[:5] == b'solid' and b'facet' in data[:400]:
        pts = [tuple(map(float, l.split()[1:4])) for l in data.decode('latin-1').splitlines() if l.strip().startswith('vertex')]
        return [pts[i:i + 3] for i in range(0, len(pts) - 2, 3)]
    n = struct.unpack_from('<I', data, 80)[0]
    tris = []
    for k in range(n):
        v = struct.unpack_from('<12f', data, 84 + 50 * k)
        tris.append([v[3:6], v[6:9], v[9:12]])
    return tris


def write_stl(tris, path):
    with open(path, 'w') as out:
        out.write('solid m\n')
        for t in tris:
            out.write('facet normal 0 0 0\nouter loop\n')
            for p in t:
                out.write('vertex %.9g %.9g %.9g\n' % tuple(p))
            out.write('endloop\nendfacet\n')
        out.write('endsolid m\n')


def area(tris):
    total = 0.0
    for a, b, c in tris:
        u = [b[i] - a[i] for i in range(3)]
        v = [c[i] - a[i] for i in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        total += 0.5 * math.sqrt(sum(x * x for x in n))
    return total


def msh_to_obj(path, out_path):
    lines = open(path).read().split('\n')
    nodes, faces, i = {}, [], 0
    while i < len(lines):
        if lines[i] == '$Nodes':
            n = int(lines[i + 1])
            for l in lines[i + 2:i + 2 + n]:
                t = l.split()
                nodes[int(t[0])] = t[1:4]
            i += 2 + n
        elif lines[i] == '$Elements':
            n = int(lines[i + 1])
            for l in lines[i + 2:i + 2 + n]:
                t = list(map(int, l.split()))
                kind, ntags = t[1], t[2]
                if kind in (2, 3):  # 3-node triangle, 4-node quadrangle
                    faces.append(t[3 + ntags:])
            i += 2 + n
        else:
            i += 1
    used, order = {}, []
    for f in faces:
        for v in f:
            if v not in nodes:
                raise SystemExit('broken: an element references missing node %d' % v)
            if v not in used:
                used[v] = len(order) + 1
                order.append(v)
    with open(out_path, 'w') as out:
        for v in order:
            out.write('v %s\n' % ' '.join(nodes[v]))
        for f in faces:
            out.write('f %s\n' % ' '.join(str(used[v]) for v in f))
    return sum(1 for f in faces if len(f) == 4)


def row(name, tool, status, start, end, metrics_path):
    cells = [name, tool, status, '%.1f' % (float(end) - float(start))]
    try:
        m = json.load(open(metrics_path)) if status == 'ok' else None
    except (OSError, ValueError):
        m = None
    if m is None:
        cells += ['—'] * 9
    else:
        yes = lambda b: 'yes' if b else 'no'
        cells += [str(m['quads']), '%.3f' % m['quad_fraction'], yes(m['closed']), yes(m['manifold']),
                  '%.3f' % m['angle_rsd'], '%.3f' % m['scaled_jacobian']['min'], '%.3f' % m['scaled_jacobian']['mean'],
                  str(m['singularities']), '%.5f' % m['hausdorff'] if m['hausdorff'] is not None else '—']
    print('| ' + ' | '.join(cells) + ' |')


def main(argv):
    cmd = argv[1]
    if cmd == 'to-stl':
        if argv[2].lower().endswith('.stl'):
            write_stl(read_stl(argv[2]), argv[3])
        else:
            V, F = read(argv[2])
            write_stl([[V[a], V[b], V[c]] for a, b, c in F], argv[3])
    elif cmd == 'area':
        print('%.12g' % area(read_stl(argv[2])))
    elif cmd == 'msh-to-obj':
        print(msh_to_obj(argv[2], argv[3]))
    elif cmd == 'row':
        row(*argv[2:8])
    else:
        raise SystemExit('unknown command ' + cmd)


if __name__ == '__main__':
    main(sys.argv)
