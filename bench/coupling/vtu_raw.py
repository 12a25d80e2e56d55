"""Reader of the binary VTU/VTP files that `riley run` writes (appended raw data, UInt64 headers).

read_arrays(path) -> dict of every data array by name (VTU or VTP).
read_vtu(path) -> dict: 'points' (n, 3), 'cells' (m, 4) tetrahedra (node indices), and every
point-data array by name ((n,) or (n, k)). Only what the T-junction study scripts need.
"""
import re
import numpy as np

_TYPES = {"Float64": np.float64, "Float32": np.float32, "Int64": np.int64, "Int32": np.int32,
          "UInt8": np.uint8, "UInt64": np.uint64}


def read_arrays(path):
    """Every appended DataArray of a VTU/VTP file of riley, by name."""
    raw = open(path, "rb").read()
    start = raw.index(b"<AppendedData")
    data = raw[raw.index(b"_", start) + 1:]
    header = raw[:start].decode("utf-8", errors="replace")
    if 'header_type="UInt64"' not in header or 'encoding="raw"' not in raw[start:start + 200].decode("latin-1"):
        raise ValueError(f"{path}: expected raw appended data with UInt64 headers")
    arrays = {}
    for m in re.finditer(r"<DataArray ([^>]*)/>", header):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        off = int(attrs["offset"])
        size = int(np.frombuffer(data[off:off + 8], dtype=np.uint64)[0])
        values = np.frombuffer(data[off + 8:off + 8 + size], dtype=_TYPES[attrs["type"]])
        k = int(attrs.get("NumberOfComponents", "1"))
        arrays[attrs["Name"]] = values.reshape(-1, k) if k > 1 else values
    return arrays


def read_vtu(path):
    arrays = read_arrays(path)
    out = {name: a for name, a in arrays.items()
           if name not in ("Points", "connectivity", "offsets", "types")}
    out["points"] = arrays["Points"]
    offsets = arrays["offsets"]
    if not np.all(np.diff(offsets) == 4):
        raise ValueError(f"{path}: only tetrahedral meshes are read")
    out["cells"] = arrays["connectivity"].reshape(-1, 4)
    return out
