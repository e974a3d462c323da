# SPDX-License-Identifier: MIT
# Prints what nibabel (Debian's python3-nibabel) reads from NIfTI files, as JSON: shape, the RAS affine
# nibabel chooses (sform, then qform), and values in data units (scl_slope/scl_inter applied) of the first
# volume, either at the given i,j,k voxels or, without any, every voxel with x fastest.
import json
import sys

import nibabel as nib
import numpy as np

path = sys.argv[1]
img = nib.load(path)
data = np.asanyarray(img.dataobj).astype(np.float64)  # dataobj applies scl_slope/scl_inter
while data.ndim > 3:
    data = data[..., 0]
out = {"shape": list(img.shape), "affine": img.affine.tolist(), "dtype": str(img.get_data_dtype())}
if len(sys.argv) > 2:
    out["values"] = [float(data[tuple(int(c) for c in ijk.split(","))]) for ijk in sys.argv[2:]]
else:
    out["values"] = data.ravel(order="F").tolist()
json.dump(out, sys.stdout)
