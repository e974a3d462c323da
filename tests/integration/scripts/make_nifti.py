# SPDX-License-Identifier: MIT
# Writes small NIfTI files with nibabel into OUTDIR for the reader tests:
#   scaled.nii      int16, scl_slope 2, scl_inter -10, oblique sform
#   qform_only.nii.gz float32, qform only (sform_code 0), qfac -1
#   pair.hdr/.img   uint8 NIfTI-1 pair
#   nifti2.nii      NIfTI-2, int32
#   four_d.nii      4D, 2 volumes
import os
import sys

import nibabel as nib
import numpy as np

out = sys.argv[1]
rng = np.random.default_rng(7)
c, s = np.cos(0.4), np.sin(0.4)
oblique = np.array([[0.8 * c, -0.8 * s, 0, 12.5], [0.8 * s, 0.8 * c, 0, -30], [0, 0, 2.5, 7], [0, 0, 0, 1]])

a = rng.integers(-300, 300, size=(5, 4, 3)).astype(np.int16)
img = nib.Nifti1Image(a, oblique)
img.header.set_slope_inter(2.0, -10.0)
img.set_qform(oblique, code=1)
img.set_sform(oblique, code=2)
nib.save(img, os.path.join(out, "scaled.nii"))

b = rng.normal(size=(4, 6, 5)).astype(np.float32)
q = np.array([[-1.5, 0, 0, 40], [0, 1.0, 0, -20], [0, 0, 1.2, 5], [0, 0, 0, 1]])
img = nib.Nifti1Image(b, None)
img.set_qform(q, code=1)
img.set_sform(None, code=0)
nib.save(img, os.path.join(out, "qform_only.nii.gz"))

c8 = rng.integers(0, 255, size=(3, 3, 2)).astype(np.uint8)
nib.save(nib.Nifti1Pair(c8, np.diag([2.0, 2.0, 3.0, 1.0])), os.path.join(out, "pair.img"))

d = rng.integers(-100000, 100000, size=(4, 3, 2)).astype(np.int32)
nib.save(nib.Nifti2Image(d, np.diag([0.5, 0.5, 0.5, 1.0])), os.path.join(out, "nifti2.nii"))

e = rng.integers(0, 1000, size=(3, 2, 2, 2)).astype(np.uint16)
nib.save(nib.Nifti1Image(e, np.eye(4)), os.path.join(out, "four_d.nii"))
print("{}")
