# SPDX-License-Identifier: MIT
# Writes a small Enhanced MR multi-frame file with pydicom: 3 frames of 4x3 pixels whose per-frame positions
# are in reverse order along the normal and whose per-frame rescale slopes differ, so a reader must use the
# per-frame functional groups to get order, geometry and values right. Prints the expected values as JSON.
import json
import sys

import numpy as np
from pydicom.dataset import Dataset, FileDataset, FileMetaDataset
from pydicom.sequence import Sequence
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

path = sys.argv[1]
meta = FileMetaDataset()
meta.MediaStorageSOPClassUID = "1.2.840.10008.5.1.4.1.1.4.1"  # Enhanced MR Image Storage
meta.MediaStorageSOPInstanceUID = generate_uid()
meta.TransferSyntaxUID = ExplicitVRLittleEndian
ds = FileDataset(path, {}, file_meta=meta, preamble=b"\0" * 128)
ds.SOPClassUID = meta.MediaStorageSOPClassUID
ds.SOPInstanceUID = meta.MediaStorageSOPInstanceUID
ds.SeriesInstanceUID = generate_uid()
ds.StudyInstanceUID = generate_uid()
ds.Modality = "MR"
ds.PatientName = "Enhanced^Test"
ds.Rows, ds.Columns, ds.NumberOfFrames = 3, 4, 3
ds.SamplesPerPixel = 1
ds.PhotometricInterpretation = "MONOCHROME2"
ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 12, 11, 1

shared = Dataset()
orient = Dataset(); orient.ImageOrientationPatient = [0, 1, 0, 0, 0, -1]  # sagittal
measures = Dataset(); measures.PixelSpacing = [0.5, 0.25]; measures.SliceThickness = 2
shared.PlaneOrientationSequence = Sequence([orient])
shared.PixelMeasuresSequence = Sequence([measures])
ds.SharedFunctionalGroupsSequence = Sequence([shared])

# normal = row x col = (0,1,0) x (0,0,-1) = (-1,0,0): frame positions decrease in x, so they increase along n
xs = [-10.0, -6.0, -8.0]  # frame 0 first along n, then frame 2, then frame 1 (2 mm apart)
slopes = [1.0, 2.0, 0.5]
intercepts = [0.0, -100.0, 10.0]
frames = []
for f in range(3):
    item = Dataset()
    pos = Dataset(); pos.ImagePositionPatient = [xs[f] * -1.0, 20.0, 30.0]
    pvt = Dataset(); pvt.RescaleSlope = slopes[f]; pvt.RescaleIntercept = intercepts[f]; pvt.RescaleType = "US"
    item.PlanePositionSequence = Sequence([pos])
    item.PixelValueTransformationSequence = Sequence([pvt])
    frames.append(item)
ds.PerFrameFunctionalGroupsSequence = Sequence(frames)

stored = np.arange(3 * 3 * 4, dtype=np.int16).reshape(3, 3, 4) - 20  # negative values exercise the sign
# 12 bits stored: the high nibble is clear, so the reader must sign-extend from bit 11 itself
ds.PixelData = (stored.astype(np.uint16) & 0x0FFF).tobytes()
ds.save_as(path, write_like_original=False)
values = [(stored[f].astype(float) * slopes[f] + intercepts[f]).ravel().tolist() for f in range(3)]
positions = [[xs[f] * -1.0, 20.0, 30.0] for f in range(3)]
json.dump({"values": values, "positions": positions}, sys.stdout)
