#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Read every .vtu and .pvd a corosub result folder holds with VTK's own XML reader
(python3-vtk9), and check the ParaView conventions of docs/mesh.md:
  - each file parses without a VTK error and has points and cells;
  - the points are the undeformed mesh: the same in every file of the folder;
  - "displacement" is a 3-vector point field; the shell's resultants, surface stresses,
    von Mises values and axes are cell fields, the same tensors in x, y, z (6-component
    symmetric tensors) and von Mises averaged at the nodes point fields; a beam's
    N, Q, M and torque are cell fields;
  - FieldData carries the values of the folder's kind (run: TimeValue; path: point,
    load_factor; modes: mode, frequency_hz; buckle: mode, load_factor), and
    mode shapes their scale: max |displacement| = max_displacement_m = 10 % of the
    smallest nonzero extent of the points;
  - every .pvd parses, lists files that exist, with the time its files' FieldData says
    (TimeValue for run, the mode or point number otherwise).
Usage: vtu_readback.py KIND DIR   (KIND: run, path, modes, buckle). Exit 0 ok, 1 failure."""
import os
import sys
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy

kind, folder = sys.argv[1], sys.argv[2]
need = {"run": ["TimeValue"], "path": ["point", "load_factor", "load_N", "tip_deflection_m"],
        "modes": ["mode", "frequency_hz", "shape_scale", "max_displacement_m"],
        "buckle": ["mode", "load_factor", "shape_scale", "max_displacement_m"]}[kind]
time_key = {"run": "TimeValue", "path": "point", "modes": "mode", "buckle": "mode"}[kind]
fails = []


class Errors:
    def __init__(self):
        self.n = 0

    def __call__(self, obj, event):
        self.n += 1


def read(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    err = Errors()
    r.AddObserver("ErrorEvent", err)
    r.GetExecutive().AddObserver("ErrorEvent", err)
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    if err.n or g is None or g.GetNumberOfPoints() == 0 or g.GetNumberOfCells() == 0:
        fails.append(f"{path}: VTK could not read it ({err.n} errors)")
        return None
    return g


vtus = []
for root, _, files in os.walk(folder):
    vtus += [os.path.join(root, f) for f in sorted(files) if f.endswith(".vtu")]
if not vtus:
    fails.append(f"{folder}: no .vtu")
points0, values = None, {}
for p in vtus:
    g = read(p)
    if g is None:
        continue
    pts = vtk_to_numpy(g.GetPoints().GetData())
    if points0 is None:
        points0 = pts
    elif pts.shape != points0.shape or abs(pts - points0).max() > 1e-9 * (1 + abs(points0).max()):
        fails.append(f"{p}: points differ from {vtus[0]}'s (not the undeformed mesh)")
    d = g.GetPointData().GetArray("displacement")
    if d is None or d.GetNumberOfComponents() != 3:
        fails.append(f"{p}: no 3-component point field 'displacement'")
        continue
    u = vtk_to_numpy(d)
    # the stress resultants as cell data, shells' also averaged at the nodes
    # (element_fields.c); lines (VTK_LINE = 3) are beams
    beam = g.GetCellType(0) == 3
    cells = ((("N_N", 1), ("Qy_N", 1), ("Qz_N", 1), ("Mt_Nm", 1), ("My0_Nm", 1), ("Mz0_Nm", 1),
              ("My1_Nm", 1), ("Mz1_Nm", 1)) if beam else
             (("N_N_per_m", 3), ("M_N", 3), ("sigma_top_Pa", 3), ("sigma_mid_Pa", 3),
              ("sigma_bottom_Pa", 3), ("von_mises_top_Pa", 1), ("axis_e1", 3), ("axis_e3", 3)))
    points = () if beam else (("N_xyz_N_per_m", 6), ("M_xyz_N", 6), ("sigma_top_xyz_Pa", 6),
                              ("sigma_mid_xyz_Pa", 6), ("sigma_bottom_xyz_Pa", 6),
                              ("von_mises_top_Pa", 1), ("von_mises_bottom_Pa", 1))
    for where, data, n, fields in (("cell", g.GetCellData(), g.GetNumberOfCells(), cells),
                                   ("point", g.GetPointData(), g.GetNumberOfPoints(), points)):
        for name, nc in fields:
            a = data.GetArray(name)
            if a is None or a.GetNumberOfComponents() != nc or a.GetNumberOfTuples() != n:
                fails.append(f"{p}: no {where} field '{name}' of {nc} components")
    if not beam:
        # the node average of the x, y, z membrane tensor keeps the invariant the
        # elements give: at a node inside the mesh its trace lies within the range of
        # the traces N11 + N22 of the elements around it
        nc_ = vtk_to_numpy(g.GetCellData().GetArray("N_N_per_m"))
        npt = vtk_to_numpy(g.GetPointData().GetArray("N_xyz_N_per_m"))
        tr_c = nc_[:, 0] + nc_[:, 1]
        lo = [float("inf")] * g.GetNumberOfPoints()
        hi = [-float("inf")] * g.GetNumberOfPoints()
        for e in range(g.GetNumberOfCells()):
            ids = g.GetCell(e).GetPointIds()
            for k in range(ids.GetNumberOfIds()):
                i = ids.GetId(k)
                lo[i], hi[i] = min(lo[i], tr_c[e]), max(hi[i], tr_c[e])
        scale = abs(tr_c).max() + 1e-300
        for i in range(g.GetNumberOfPoints()):
            t = npt[i, 0] + npt[i, 1] + npt[i, 2]
            if t < lo[i] - 1e-9 * scale or t > hi[i] + 1e-9 * scale:
                fails.append(f"{p}: node {i}: trace of N_xyz {t:.6g} outside its elements' "
                             f"[{lo[i]:.6g}, {hi[i]:.6g}]")
                break
    fd = g.GetFieldData()
    got = {}
    for name in need:
        a = fd.GetArray(name)
        if a is None or a.GetNumberOfTuples() != 1:
            fails.append(f"{p}: FieldData lacks '{name}'")
        else:
            got[name] = a.GetValue(0)
    values[os.path.relpath(p, folder)] = got
    if kind in ("modes", "buckle") and "max_displacement_m" in got:
        ext = pts.max(axis=0) - pts.min(axis=0)
        small = min(e for e in ext if e > 1e-9 * ext.max())
        umax = abs(u).max()
        if abs(umax - got["max_displacement_m"]) > 1e-6 * umax or abs(umax - 0.1 * small) > 1e-6 * umax:
            fails.append(f"{p}: max |u| = {umax:.6g}, max_displacement_m = "
                         f"{got['max_displacement_m']:.6g}, 10 % of the smallest extent = {0.1 * small:.6g}")

pvds = [f for f in sorted(os.listdir(folder)) if f.endswith(".pvd")]
if not pvds:
    fails.append(f"{folder}: no .pvd collection")
listed = set()
for f in pvds:
    try:
        tree = ET.parse(os.path.join(folder, f))
    except ET.ParseError as e:
        fails.append(f"{f}: not XML: {e}")
        continue
    for ds in tree.getroot().iter("DataSet"):
        rel, t = ds.get("file"), float(ds.get("timestep"))
        listed.add(rel)
        if not os.path.exists(os.path.join(folder, rel)):
            fails.append(f"{f}: lists {rel}, which does not exist")
        elif rel in values and time_key in values[rel] and abs(values[rel][time_key] - t) > 1e-9 * (1 + abs(t)):
            fails.append(f"{f}: {rel} at time {t}, its FieldData {time_key} = {values[rel][time_key]}")
for rel in values:
    if rel not in listed:
        fails.append(f"{rel}: in no .pvd of {folder}")

for m in fails:
    print("FAIL:", m)
print(f"{'FAIL' if fails else 'ok'}: {kind} {folder}: {len(vtus)} .vtu, {len(pvds)} .pvd read by "
      f"VTK {vtk.vtkVersion.GetVTKVersion()}")
sys.exit(1 if fails else 0)
