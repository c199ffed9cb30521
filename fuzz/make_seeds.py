#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into OUT/<target>/ (run by scripts/fuzz.sh; nothing
here is committed): small synthesized meshes in every encoding (ASCII and binary OFF, ascii and
binary little/big-endian PLY, ASCII and binary STL, OBJ), slices of the real meshes of
../shared/data/meshes (whole files under 64 KiB, the first 1, 4 and 16 KiB of the others: the
truncated ones exercise the error paths), upload envelopes around the small meshes, and
serialized JobSpecs for the options target. Usage: make_seeds.py OUT [MESH_DIR]"""
import os
import struct
import sys

OUT = sys.argv[1]
MESH_DIR = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', 'shared', 'data', 'meshes')

TET_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
QUAD_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0.5, 0.5, 1)]
QUAD_F = [(0, 3, 2, 1), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)]


def obj(v, f):
    return ''.join('v %g %g %g\n' % p for p in v) + ''.join(
        'f ' + ' '.join(str(i + 1) for i in face) + '\n' for face in f)


def off_ascii(v, f):
    return 'OFF\n%d %d 0\n' % (len(v), len(f)) + ''.join('%g %g %g\n' % p for p in v) + ''.join(
        '%d ' % len(face) + ' '.join(map(str, face)) + '\n' for face in f)


def off_binary(v, f, big, colour):
    e = '>' if big else '<'
    b = b'OFF BINARY\n' + struct.pack(e + '3i', len(v), len(f), 0)
    for p in v:
        b += struct.pack(e + '3f', *p)
    for face in f:
        b += struct.pack(e + 'i', len(face)) + struct.pack(e + '%di' % len(face), *face)
        if colour:
            b += struct.pack(e + 'i', 0)
    return b


def ply(v, f, enc):
    head = 'ply\nformat %s 1.0\ncomment seed\nelement vertex %d\nproperty float x\nproperty float y\n' \
           'property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n' % (
               enc, len(v), len(f))
    if enc == 'ascii':
        return (head + ''.join('%g %g %g\n' % p for p in v) + ''.join(
            '%d ' % len(face) + ' '.join(map(str, face)) + '\n' for face in f)).encode()
    e = '<' if enc == 'binary_little_endian' else '>'
    b = head.encode()
    for p in v:
        b += struct.pack(e + '3f', *p)
    for face in f:
        b += struct.pack(e + 'B', len(face)) + struct.pack(e + '%di' % len(face), *face)
    return b


def stl_ascii(v, f):
    s = 'solid seed\n'
    for face in f:
        s += ' facet normal 0 0 1\n  outer loop\n' + ''.join(
            '   vertex %g %g %g\n' % v[i] for i in face[:3]) + '  endloop\n endfacet\n'
    return s + 'endsolid seed\n'


def stl_binary(v, f):
    b = b'seed'.ljust(80, b' ') + struct.pack('<I', len(f))
    for face in f:
        b += struct.pack('<3f', 0, 0, 1) + b''.join(struct.pack('<3f', *v[i]) for i in face[:3]) + b'\0\0'
    return b


def put(target, name, data):
    d = os.path.join(OUT, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), 'wb') as fh:
        fh.write(data.encode() if isinstance(data, str) else data)


small = {
    'obj': [('tet.obj', obj(TET_V, TET_F)), ('pyramid.obj', obj(QUAD_V, QUAD_F))],
    'off': [('tet.off', off_ascii(TET_V, TET_F)), ('pyramid.off', off_ascii(QUAD_V, QUAD_F)),
            ('tet_le.off', off_binary(TET_V, TET_F, False, False)),
            ('tet_be_colour.off', off_binary(TET_V, TET_F, True, True))],
    'ply': [('tet_ascii.ply', ply(TET_V, TET_F, 'ascii')),
            ('tet_le.ply', ply(TET_V, TET_F, 'binary_little_endian')),
            ('pyramid_be.ply', ply(QUAD_V, QUAD_F, 'binary_big_endian'))],
    'stl': [('tet_ascii.stl', stl_ascii(TET_V, TET_F)), ('tet_binary.stl', stl_binary(TET_V, TET_F))],
}
for fmt, seeds in small.items():
    for name, data in seeds:
        put('fuzz_' + fmt, name, data)

if os.path.isdir(MESH_DIR):
    for name in sorted(os.listdir(MESH_DIR)):
        ext = name.rsplit('.', 1)[-1].lower()
        if ext not in small:
            continue
        with open(os.path.join(MESH_DIR, name), 'rb') as fh:
            data = fh.read()
        if len(data) <= 65536:
            put('fuzz_' + ext, name, data)
        for k in (1024, 4096, 16384):
            put('fuzz_' + ext, '%s.head%d' % (name, k), data[:k])

# repair: a tetrahedron, a pyramid with a quad, a soup with a duplicate face and a pinch vertex.
def repair_seed(v, f, flags=0):
    b = bytes([((len(v) - 1) & 63) | flags]) + b''.join(bytes(int(c) % 16 for c in p) for p in v)
    return b + b''.join(bytes([len(face)] + list(face)) for face in f)


put('fuzz_repair', 'tet', repair_seed(TET_V, TET_F))
put('fuzz_repair', 'pyramid_polygons', repair_seed(QUAD_V, QUAD_F, 128))
put('fuzz_repair', 'duplicate_face', repair_seed(TET_V, TET_F + [(0, 1, 2), (0, 2, 1)]))
put('fuzz_repair', 'bowtie', repair_seed(TET_V + [(2, 2, 2), (3, 1, 2)], [(0, 1, 2), (0, 4, 5)]))

# upload: structured-mode envelopes (flags, wire format, chunks) around the small meshes.
WIRE = {'obj': 2, 'off': 3, 'ply': 4, 'stl': 5}
for fmt, seeds in small.items():
    for name, data in seeds:
        data = data.encode() if isinstance(data, str) else data
        put('fuzz_upload', name, bytes([0, WIRE[fmt], 2]) + data)
        put('fuzz_upload', name + '.nosha', bytes([4, WIRE[fmt], 0]) + data)
packed = b''.join(struct.pack('<3d', *p) for p in TET_V) + b''.join(struct.pack('<3I', *f) for f in TET_F)
put('fuzz_upload', 'tet.packed', bytes([64, 1, 1, 4, 4, 3]) + packed)


# options: serialized dcquad.v1.JobSpec (hand-encoded protobuf), byte 0 the thread cap.
def varint(n):
    out = b''
    while True:
        b = n & 0x7f
        n >>= 7
        out += bytes([b | (0x80 if n else 0)])
        if not n:
            return out


def field(num, wire, payload):
    key = varint(num << 3 | wire)
    if wire == 0:
        return key + varint(payload)
    if wire == 1:
        return key + struct.pack('<d', payload)
    return key + varint(len(payload)) + payload


opts = field(1, 0, 2000) + field(2, 0, 4) + field(3, 0, 7) + field(4, 1, 30.0) + field(5, 0, 3) + field(6, 0, 3)
mesh_header = field(1, 0, 3) + field(5, 0, 100) + field(6, 2, b'\0' * 32)
put('fuzz_options', 'full', b'\x03' + field(1, 2, mesh_header) + field(2, 2, opts) + field(3, 1, 5.0) + field(4, 2, b'job'))
put('fuzz_options', 'empty', b'\x00')
put('fuzz_options', 'bad_angle', b'\x01' + field(2, 2, field(4, 1, 181.0)))
put('fuzz_options', 'zero_threads', b'\x07' + field(2, 2, field(2, 0, 0) + field(6, 0, 5)))
print('seeds written to', OUT)
