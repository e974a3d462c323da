# SPDX-License-Identifier: MIT
# Prints what pydicom (Debian's python3-pydicom) reads from DICOM files, as JSON, so the Palpate tests can
# compare their own reader with an independent one: geometry tags and every pixel in data units.
import json
import sys

import numpy as np
import pydicom
from pydicom.pixel_data_handlers.util import apply_modality_lut

out = []
for path in sys.argv[1:]:
    ds = pydicom.dcmread(path)
    entry = {"path": path, "rows": int(ds.Rows), "cols": int(ds.Columns),
             "frames": int(ds.get("NumberOfFrames", 1) or 1)}
    for key in ("ImagePositionPatient", "ImageOrientationPatient", "PixelSpacing", "GridFrameOffsetVector"):
        if key in ds:
            entry[key] = [float(v) for v in ds.data_element(key).value]
    try:
        arr = ds.pixel_array
        arr = apply_modality_lut(arr, ds).astype(np.float64)
        if "DoseGridScaling" in ds:
            arr = arr * float(ds.DoseGridScaling)
        entry["values"] = arr.ravel().tolist()  # frame, row, column order: x fastest as in Palpate
    except Exception as e:  # pydicom on Debian has no JPEG decoders; the test then skips value checks
        entry["decodeError"] = str(e)
    out.append(entry)
json.dump(out, sys.stdout)
