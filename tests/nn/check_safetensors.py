#!/usr/bin/env python3
"""Independent safetensors reader (standard library only) used by the nn tests.

Parses FILE the way the safetensors specification describes it, checks the layout and
prints one line per tensor ("name dtype [shape] values...") and one per metadata entry
("metadata key value"). Exits non-zero on any violation.
"""
import json
import math
import struct
import sys


def shortest(x):
    """Shortest decimal that rounds back to the same float32, as a Python float repr."""
    if math.isnan(x) or math.isinf(x):
        return repr(x)
    for digits in range(1, 10):
        text = "%.*g" % (digits, x)
        if struct.unpack("<f", struct.pack("<f", float(text)))[0] == x:
            return repr(float(text))
    return repr(x)


def main(path):
    with open(path, "rb") as f:
        data = f.read()
    (n,) = struct.unpack("<Q", data[:8])
    assert 8 + n <= len(data), "header length past end of file"
    header = json.loads(data[8 : 8 + n].decode("utf-8"))
    assert isinstance(header, dict), "header is not an object"
    body = data[8 + n :]
    metadata = header.pop("__metadata__", {})
    assert all(isinstance(v, str) for v in metadata.values()), "non-string metadata"
    covered = 0
    for name, info in sorted(header.items(), key=lambda kv: kv[1]["data_offsets"]):
        begin, end = info["data_offsets"]
        assert begin == covered, "gap or overlap at " + name
        assert info["dtype"] == "F32", "unexpected dtype for " + name
        count = 1
        for d in info["shape"]:
            count *= d
        assert end - begin == 4 * count, "byte count mismatch for " + name
        values = struct.unpack("<%df" % count, body[begin:end])
        shape = "[" + ", ".join(str(d) for d in info["shape"]) + "]"
        print(name, info["dtype"], shape, *[shortest(v) for v in values])
        covered = end
    assert covered == len(body), "trailing bytes"
    for key in sorted(metadata):
        print("metadata", key, metadata[key])


if __name__ == "__main__":
    main(sys.argv[1])
