# SPDX-License-Identifier: MIT
# Writes small NRRD files by hand (header text + numpy bytes, gzip from Python's zlib) into OUTDIR and prints,
# per file, the voxels (x fastest) and the LPS index-to-world affine a correct reader must produce.
import gzip
import json
import os
import sys

import numpy as np

out = sys.argv[1]
rng = np.random.default_rng(3)
expected = {}


def fmt_vec(v):
    return "(" + ",".join(repr(float(x)) for x in v) + ")"


def write(name, header_lines, payload, data, lps_affine, detached=None):
    header = "\n".join(["NRRD0004"] + header_lines) + "\n\n"
    with open(os.path.join(out, name), "wb") as f:
        f.write(header.encode())
        if detached is None:
            f.write(payload)
    if detached is not None:
        with open(os.path.join(out, detached), "wb") as f:
            f.write(payload)
    expected[name] = {"values": data.ravel(order="F").astype(float).tolist(), "affine": lps_affine.tolist()}


a = rng.integers(-2000, 2000, size=(4, 3, 2)).astype("<i2")
dirs = np.array([[0.6, 0.0, 0.0], [0.0, 0.0, 0.7], [0.0, -1.5, 0.0]])  # rows: axis 0, 1, 2
origin = np.array([-10.0, 20.0, 5.0])
aff = np.eye(4); aff[:3, :3] = dirs.T; aff[:3, 3] = origin
write("lps_raw.nrrd", ["type: short", "dimension: 3", "space: left-posterior-superior", "sizes: 4 3 2",
                       "space directions: " + " ".join(fmt_vec(d) for d in dirs), "kinds: domain domain domain",
                       "endian: little", "encoding: raw", "space origin: " + fmt_vec(origin),
                       "modality:=CT"], a.tobytes(order="F"), a, aff)

b = rng.normal(size=(3, 5, 4)).astype("<f4")
ras_dirs = np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]])
ras_origin = np.array([30.0, -40.0, 12.0])
flip = np.diag([-1.0, -1.0, 1.0])
aff = np.eye(4); aff[:3, :3] = flip @ ras_dirs.T; aff[:3, 3] = flip @ ras_origin
write("ras_gzip.nrrd", ["type: float", "dimension: 3", "space: RAS", "sizes: 3 5 4",
                        "space directions: " + " ".join(fmt_vec(d) for d in ras_dirs), "endian: little",
                        "encoding: gzip", "space origin: " + fmt_vec(ras_origin)],
      gzip.compress(b.tobytes(order="F")), b, aff)

c = rng.integers(0, 60000, size=(2, 3, 4)).astype(">u2")
aff = np.diag([0.5, 0.25, 4.0, 1.0])
write("detached.nhdr", ["type: ushort", "dimension: 3", "sizes: 2 3 4", "spacings: 0.5 0.25 4", "endian: big",
                        "encoding: raw", "byte skip: 16", "data file: detached.raw"],
      b"\xff" * 16 + c.tobytes(order="F"), c, aff, detached="detached.raw")

d = rng.integers(0, 255, size=(5, 4)).astype(np.uint8)
aff = np.eye(4)
write("image2d.nrrd", ["type: uchar", "dimension: 2", "sizes: 5 4", "encoding: raw"], d.tobytes(order="F"),
      d.reshape(5, 4, 1), aff)

json.dump(expected, sys.stdout)
