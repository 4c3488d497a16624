#!/usr/bin/python3
# Seeds for fuzz_demo_stream: what the reading child (core/src/record/read_demos.cpp) sends
# back for a dataset (record/demo_stream.hpp), written from the dataset with h5py.
#   fuzz/make_demo_stream_corpus.py SOURCE.h5 fuzz/corpus/demo_stream
# SOURCE: the dataset fuzz/make_demos_corpus.py starts from
import os
import struct
import sys

import h5py
import numpy as np

source, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)


def text(s):
    b = s.encode()
    return struct.pack("<I", len(b)) + b


def value(name, v):
    head = lambda kind: kind.encode() + text(name)
    if isinstance(v, (bytes, str)):
        return head("s") + text(v if isinstance(v, str) else v.decode())
    if isinstance(v, (int, np.integer)):
        return head("i") + struct.pack("<q", int(v))
    if isinstance(v, (float, np.floating)):
        return head("f") + struct.pack("<d", float(v))
    a = np.asarray(v, dtype="<f8")
    return head("a") + struct.pack("<I", a.ndim) + b"".join(struct.pack("<Q", d) for d in a.shape) + a.tobytes()


def stream(f):
    records = [value("data@" + k, v) for k, v in f["data"].attrs.items()]
    for name in f["data"]:
        if not name.startswith("demo_"):
            continue
        at = "data/" + name
        records.append(value(at, "group"))
        records += [value(at + "@" + k, v) for k, v in f[at].attrs.items()]
        records.append(value(at + "/time", f[at + "/time"][...]))
        for s in f[at + "/obs"]:
            records.append(value(at + "/obs/" + s, f[at + "/obs/" + s][...]))
    return b"".join(records)


with h5py.File(source) as f:
    whole = stream(f)
open(os.path.join(out, "recorded"), "wb").write(whole)
open(os.path.join(out, "cut_short"), "wb").write(whole[: len(whole) // 2])
open(os.path.join(out, "child_refused"), "wb").write(b"e" + text("data/demo_0/time: is an external link"))
open(os.path.join(out, "huge_array"), "wb").write(
    b"a" + text("data/demo_0/time") + struct.pack("<IQQ", 2, 2**40, 2**40))
