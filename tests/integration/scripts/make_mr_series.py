# SPDX-License-Identifier: MIT
# Makes small series from pydicom's MR_small.dcm in OUTDIR: copies with new UIDs and positions.
#   uniform  - 5 slices 3 mm apart along an oblique normal, written in shuffled order, slice 2 with RescaleSlope 2
#   samepos  - 3 slices all at one position
#   liar     - 1 file whose Rows/Columns/NumberOfFrames claim 65535 x 65535 x 1000 (pixel data unchanged)
# Prints [{"path", "ipp", "slope", "intercept"}] as JSON.
import json
import os
import sys

import numpy as np
import pydicom
from pydicom.data import get_testdata_file
from pydicom.uid import generate_uid

out_dir, mode = sys.argv[1], sys.argv[2]
src = pydicom.dcmread(get_testdata_file("MR_small.dcm"))
series_uid = generate_uid()
c, s = np.cos(0.3), np.sin(0.3)
row = np.array([c, s, 0.0]); col = np.array([0.0, 0.0, -1.0])
normal = np.cross(row, col)
origin = np.array([-20.0, 5.0, 40.0])
written = []
order = {"uniform": [3, 0, 4, 1, 2], "samepos": [0, 1, 2], "liar": [0]}[mode]
for n, k in enumerate(order):
    ds = src.copy()
    ds.SeriesInstanceUID = series_uid
    ds.SOPInstanceUID = generate_uid()
    ds.file_meta.MediaStorageSOPInstanceUID = ds.SOPInstanceUID
    ds.InstanceNumber = k + 1
    ds.ImageOrientationPatient = [float(v) for v in np.concatenate([row, col])]
    ipp = origin + (normal * 3.0 * k if mode == "uniform" else 0.0)
    ds.ImagePositionPatient = [float(v) for v in ipp]
    slope = 2.0 if (mode == "uniform" and k == 2) else 1.0
    ds.RescaleSlope = slope
    ds.RescaleIntercept = -5
    if mode == "liar":
        ds.Rows, ds.Columns, ds.NumberOfFrames = 65535, 65535, 1000
    path = os.path.join(out_dir, "IM%04d" % n)
    ds.save_as(path)
    written.append({"path": path, "ipp": [float(v) for v in ipp], "slope": slope, "intercept": -5.0})
json.dump(written, sys.stdout)
