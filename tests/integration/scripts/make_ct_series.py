# SPDX-License-Identifier: MIT
# Writes a generated multi-slice CT series into OUTDIR: N axial slices of COLSxROWS (default 48x40) int16 (CT Image Storage,
# explicit VR little endian, RescaleIntercept -1024), 2.5 mm apart, a bright ball in water inside air, written in
# shuffled order so that a reader must sort them. Patient "Palpate^Phantom", ID PALP-CT-1, study date 20260315.
# Usage: make_ct_series.py OUTDIR [N] [ROWS COLS]. Prints {"study_uid", "series_uid", "instances"} as JSON.
import json
import os
import random
import struct
import sys

import pydicom
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

out_dir = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 24
rows, cols = (int(sys.argv[3]), int(sys.argv[4])) if len(sys.argv) > 4 else (40, 48)
study_uid, series_uid, frame_uid = generate_uid(), generate_uid(), generate_uid()
order = list(range(n))
random.Random(7).shuffle(order)
for written, k in enumerate(order):
    z = k - (n - 1) / 2.0
    stored = []
    for y in range(rows):
        for x in range(cols):
            r2 = (x - cols / 2.0) ** 2 + (y - rows / 2.0) ** 2 + (z * 1.5) ** 2
            hu = (700 if r2 < 150 else 40 if r2 < 380 else -1000) + (x + 3 * y + 5 * k) % 17
            stored.append(hu + 1024)

    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = pydicom.uid.CTImageStorage
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds = Dataset()
    ds.file_meta = meta
    ds.is_little_endian, ds.is_implicit_VR = True, False
    ds.SOPClassUID, ds.SOPInstanceUID = meta.MediaStorageSOPClassUID, meta.MediaStorageSOPInstanceUID
    ds.PatientName, ds.PatientID, ds.PatientBirthDate, ds.PatientSex = "Palpate^Phantom", "PALP-CT-1", "19700101", "O"
    ds.StudyInstanceUID, ds.SeriesInstanceUID, ds.FrameOfReferenceUID = study_uid, series_uid, frame_uid
    ds.StudyDate, ds.StudyTime, ds.SeriesDate = "20260315", "101500", "20260315"
    ds.StudyDescription, ds.SeriesDescription = "Generated phantom", "Generated CT ball"
    ds.AccessionNumber, ds.StudyID, ds.SeriesNumber, ds.InstanceNumber = "ACC-PALP-1", "1", 3, k + 1
    ds.Modality, ds.Manufacturer = "CT", "Palpate tests"
    ds.ImageOrientationPatient = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
    ds.ImagePositionPatient = [-30.0, -25.0, -40.0 + 2.5 * k]
    ds.SliceThickness, ds.PixelSpacing = 2.5, [1.25, 1.25]
    ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
    ds.Rows, ds.Columns = rows, cols
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 1
    ds.RescaleIntercept, ds.RescaleSlope, ds.RescaleType = -1024, 1, "HU"
    ds.PixelData = struct.pack("<%dh" % len(stored), *stored)
    ds.save_as(os.path.join(out_dir, "CT%04d.dcm" % written), write_like_original=False)
json.dump({"study_uid": study_uid, "series_uid": series_uid, "instances": n}, sys.stdout)
