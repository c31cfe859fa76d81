"""Rewrites every episode's observations of DATASET_DIR's main_data.hdf5 in another float type
(float16 or float64), leaving metadata.json as it is (saying float32)."""
import sys

import h5py

path, dtype = sys.argv[1] + "/data/main_data.hdf5", sys.argv[2]
with h5py.File(path, "r+") as f:
    for name in f:
        group = f[name]
        values = group["observations"][()]
        del group["observations"]
        group.create_dataset("observations", data=values.astype(dtype))
