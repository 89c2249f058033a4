#!/usr/bin/env python3
"""Makes the Exodus files of the bad-input corpus: a valid mesh from good_mesh.xml (shrike-mesh),
then broken copies of it (truncated, overwritten, or rewritten with netCDF4 with one thing wrong).

make_meshes.py SHRIKE_MESH OUTDIR   (writes OUTDIR/meshes/*.e)
"""
import os
import random
import shutil
import subprocess
import sys

import netCDF4
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
shrike_mesh, out = sys.argv[1], os.path.join(sys.argv[2], "meshes")
os.makedirs(out, exist_ok=True)
good = os.path.join(out, "good.e")
subprocess.run([shrike_mesh, os.path.join(here, "good_mesh.xml"), "-o", good], check=True,
               stdout=subprocess.DEVNULL)
data = open(good, "rb").read()


def raw(name, content):
    with open(os.path.join(out, name + ".e"), "wb") as f:
        f.write(content)


raw("empty", b"")
raw("text", b"this is a text file, not an Exodus mesh\n" * 20)
raw("truncated_header", data[:100])
raw("truncated_half", data[: len(data) // 2])
raw("truncated_one_byte", data[:-1])
raw("zeros", bytes(len(data)))
rng = random.Random(8)
raw("random", bytes(rng.randrange(256) for _ in range(len(data))))
raw("header_garbled", data[:4] + bytes(rng.randrange(256) for _ in range(200)) + data[204:])
raw("hdf5_garbage", b"\x89HDF\r\n\x1a\n" + bytes(rng.randrange(256) for _ in range(4000)))
d = os.path.join(out, "directory.e")
if not os.path.isdir(d):
    os.makedirs(d)


def rewrite(name, fmt=None, dims=None, values=None, attrs=None, drop=(), edit=None, dropdims=()):
    """Copies good.e to NAME.e with dimensions resized or dropped (with their variables),
    variables replaced or dropped."""
    dims, values, attrs = dims or {}, values or {}, attrs or {}
    src = netCDF4.Dataset(good)
    src.set_auto_mask(False)
    dst = netCDF4.Dataset(os.path.join(out, name + ".e"), "w", format=fmt or src.data_model)
    dst.setncatts({k: src.getncattr(k) for k in src.ncattrs()})
    for k, v in src.dimensions.items():
        if k in dropdims:
            continue
        dst.createDimension(k, None if v.isunlimited() else dims.get(k, len(v)))
    for k, v in src.variables.items():
        if k in drop or any(x in dropdims for x in v.dimensions):
            continue
        w = dst.createVariable(k, v.dtype, v.dimensions)
        w.set_auto_mask(False)
        a = {x: v.getncattr(x) for x in v.ncattrs()}
        a.update(attrs.get(k, {}))
        w.setncatts(a)
        val = values.get(k)
        if val is None:
            val = v[:]
            if edit and k in edit:
                val = edit[k](np.array(val))
        if w.shape and all(n > 0 for n in w.shape) or not w.dimensions:
            w[:] = val
    src.close()
    dst.close()


def setv(k, f):
    return {k: f}


def at(idx, value):
    def f(a):
        a[idx] = value
        return a
    return f


src = netCDF4.Dataset(good)
conn2 = np.array(src.variables["connect2"][:])
src.close()

inv = conn2.copy()
inv[0] = np.concatenate([conn2[0][4:], conn2[0][:4]])  # top and bottom swapped: volume < 0
rewrite("inverted", values={"connect2": inv})
zv = conn2.copy()
zv[0] = np.concatenate([conn2[0][:4], conn2[0][:4]])  # top face = bottom face: volume 0
rewrite("zero_volume", values={"connect2": zv})
rewrite("dup_node_ids", edit=setv("node_num_map", at(1, 1)))
rewrite("dup_elem_ids", edit=setv("elem_num_map", at(30, 29)))
rewrite("conn_out_of_range", edit=setv("connect2", at((0, 0), 1000)))
rewrite("conn_zero", edit=setv("connect2", at((0, 0), 0)))
rewrite("nan_coords", edit=setv("coordx", at(3, np.nan)))
rewrite("inf_coords", edit=setv("coordz", at(30, np.inf)))
rewrite("nodeset_out_of_range", edit=setv("node_ns2", at(0, 999)))
rewrite("tetra", dims={"num_nod_per_el2": 4}, values={"connect2": conn2[:, :4]},
        attrs={"connect2": {"elem_type": "TETRA4"}})
rewrite("wedge", dims={"num_nod_per_el2": 6}, values={"connect2": conn2[:, :6]},
        attrs={"connect2": {"elem_type": "WEDGE6"}})
rewrite("bad_type_name", attrs={"connect2": {"elem_type": "BOGUS"}})
rewrite("npe_mismatch", dims={"num_nod_per_el2": 4}, values={"connect2": conn2[:, :4]})


def names(*ns):
    a = np.zeros((len(ns), 33), dtype="S1")
    for r, n in enumerate(ns):
        for c, ch in enumerate(n):
            a[r, c] = ch.encode()
    return a


rewrite("dup_block_names", values={"eb_names": names("plate", "plate")})
rewrite("sphere_no_volume", dims={"num_att_in_blk1": 1},
        edit={"attrib1": lambda a: a[:, :1], "attrib_name1": lambda a: a[:1]})
rewrite("sphere_negative_volume", edit=setv("attrib1", lambda a: np.stack([a[:, 0], -a[:, 1]], 1)))
rewrite("sphere_inf_volume", edit=setv("attrib1", lambda a: np.stack([a[:, 0], np.inf * a[:, 1]], 1)))
rewrite("sphere_nan_volume", edit=setv("attrib1", lambda a: np.stack([a[:, 0], np.nan * a[:, 1]], 1)))
rewrite("no_coordinates", drop=("coordx", "coordy", "coordz"))
# An empty HEX8 block: netCDF-3 cannot hold a zero-length fixed dimension, netCDF-4 can.
rewrite("empty_block", fmt="NETCDF4", dims={"num_el_in_blk2": 0, "num_elem": 27},
        values={"connect2": np.zeros((0, 8), dtype="i4")},
        edit={"elem_num_map": lambda a: a[:27]}, dropdims=("num_side_sets",) + tuple(f"num_side_ss{k}" for k in range(1, 8)))
# Files as other writers make them (issue 19 §2): a 2-D file; a SPHERE block with one attribute
# and no attribute names (by position the radius: no volumes).
rewrite("two_d", dims={"num_dim": 2}, drop=("coordz",), edit={"coor_names": lambda a: a[:2]})
rewrite("sphere_one_unnamed_attribute", dims={"num_att_in_blk1": 1},
        edit={"attrib1": lambda a: a[:, :1], "attrib_name1": lambda a: np.zeros_like(a[:1])})
# A valid netCDF-4 (HDF5) mesh cut in half: the reader opens HDF5 files in a child process.
rewrite("hdf5_whole", fmt="NETCDF4")
h = open(os.path.join(out, "hdf5_whole.e"), "rb").read()
raw("hdf5_truncated", h[: len(h) // 2])
print(f"meshes in {out}")
