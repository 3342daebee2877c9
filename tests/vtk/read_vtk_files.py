# SPDX-License-Identifier: MIT
"""Reads polygrain's VTK output with VTK itself (vtkPolyDataReader, the reader ParaView uses for legacy .vtk files).

  read_vtk_files.py --reference DIR...  every scene folder DIR holds reference.json (tests/vtk/write_vtk_reference.cpp):
                                        each file it names must read without an error or a warning, with the point
                                        and cell counts, the cell kind and the field values the simulation had, and
                                        the three .vtk.series files must list exactly the snapshots, with their times
  read_vtk_files.py --series DIR...     any output folder (an example's --out): every .vtk.series file in it must be
                                        valid JSON whose files exist and read cleanly, each with a TIME equal to the
                                        series' time and the structure of its kind

Prints one line per file and exits 1 at the first mismatch, naming the file, the field and both values.
"""
import json
import math
import os
import sys

try:
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkCommonCore import vtkCommand, vtkObject
    from vtkmodules.vtkIOLegacy import vtkPolyDataReader
except ImportError as e:  # the ctest driver (run_reader.cmake) checks this first; this is for a direct run
    sys.exit(f"read_vtk_files.py: VTK's Python modules are missing ({e}); on Debian: apt-get install python3-vtk9")

# Doubles are written with 17 significant digits: VTK's parser should give them back to the last bit or two.
RELATIVE = 1e-14


class Mismatch(Exception):
    pass


def close(a, b, scale=1.0):
    return abs(a - b) <= RELATIVE * max(abs(a), abs(b), scale) or (math.isnan(a) and math.isnan(b))


def read(path):
    """The vtkPolyData of a legacy file; any error or warning VTK reports is a failure."""
    if not os.path.isfile(path):
        raise Mismatch(f"{path}: missing")
    messages = []

    @calldata_type(VTK_STRING)
    def report(obj, event, text):
        messages.append(f"{event}: {text.strip()}")

    reader = vtkPolyDataReader()
    reader.SetFileName(path)
    for event in (vtkCommand.ErrorEvent, vtkCommand.WarningEvent):
        reader.AddObserver(event, report)
    reader.ReadAllScalarsOn()
    reader.ReadAllVectorsOn()
    reader.ReadAllFieldsOn()
    reader.Update()
    if messages or reader.GetErrorCode() != 0:
        raise Mismatch(f"{path}: VTK reported {messages or 'error code ' + str(reader.GetErrorCode())}")
    if not reader.IsFilePolyData():
        raise Mismatch(f"{path}: not a POLYDATA file for VTK")
    return reader.GetOutput()


def array(data, name, path, where="cell"):
    attributes = data.GetCellData() if where == "cell" else data.GetPointData()
    a = attributes.GetArray(name)
    if a is None:
        raise Mismatch(f"{path}: no {where} array '{name}'")
    return a


def field(data, name, path):
    a = data.GetFieldData().GetArray(name)
    if a is None or a.GetNumberOfTuples() != 1:
        raise Mismatch(f"{path}: no field data '{name}' with one value")
    return a.GetValue(0)


def component(a, k, c):
    return a.GetComponent(k, c)


def expect_equal(what, got, expected, path):
    if got != expected:
        raise Mismatch(f"{path}: {what} is {got}, expected {expected}")


def expect_values(what, got, expected, path, scale=1.0):
    """got: a list of floats read by VTK; expected: the reference's list."""
    expect_equal(f"the length of {what}", len(got), len(expected), path)
    for k, (g, e) in enumerate(zip(got, expected)):
        if not close(g, e, scale):
            raise Mismatch(f"{path}: {what}[{k}] is {g!r}, the simulation had {e!r}")


def cells_of(data):
    """The number of cells of each kind (VTK counts VERTICES, LINES and POLYGONS separately)."""
    return data.GetNumberOfVerts(), data.GetNumberOfLines(), data.GetNumberOfPolys()


def column(a, c=0):
    return [component(a, k, c) for k in range(a.GetNumberOfTuples())]


def check_bodies(path, ref, time):
    data = read(path)
    expect_equal("the point count", data.GetNumberOfPoints(), ref["points"], path)
    expect_equal("the cells (verts, lines, polys)", cells_of(data), (0, 0, ref["cells"]), path)
    if not close(field(data, "TIME", path), time):
        raise Mismatch(f"{path}: TIME is {field(data, 'TIME', path)}, the snapshot time is {time}")
    expect_values("id", column(array(data, "id", path)), list(range(ref["cells"])), path)
    velocity = array(data, "velocity", path)
    expect_equal("velocity components", velocity.GetNumberOfComponents(), 3, path)
    expect_values("velocity x", column(velocity, 0), ref["velocity_x"], path, 1e-300)
    expect_values("velocity y", column(velocity, 1), ref["velocity_y"], path, 1e-300)
    expect_values("angular_velocity", column(array(data, "angular_velocity", path)), ref["angular_velocity"], path, 1e-300)
    # The first vertex of each polygon, through the polygon's own connectivity.
    polys = data.GetPolys()
    ids = polys.GetConnectivityArray()
    offsets = polys.GetOffsetsArray()
    first = [data.GetPoint(int(ids.GetValue(int(offsets.GetValue(c)))))[0] for c in range(ref["cells"])]
    expect_values("the first vertex's x of each polygon", first, ref["first_vertex_x"], path)
    return f"{ref['cells']} polygons, {ref['points']} points"


def check_contacts(path, ref, time):
    data = read(path)
    n = ref["points"]
    expect_equal("the point count", data.GetNumberOfPoints(), n, path)
    expect_equal("the cells (verts, lines, polys)", cells_of(data), (n, 0, 0), path)
    if not close(field(data, "TIME", path), time):
        raise Mismatch(f"{path}: TIME differs from the snapshot time {time}")
    if n:
        expect_values("fn", column(array(data, "fn", path, "point")), ref["fn"], path, 1e-300)
        expect_values("point x", [data.GetPoint(k)[0] for k in range(n)], ref["x"], path)
        expect_values("body_j", column(array(data, "body_j", path, "point")), ref["body_j"], path)
        force = array(data, "force", path, "point")
        expect_equal("force components", force.GetNumberOfComponents(), 3, path)
    return f"{n} contacts"


def check_walls(path, ref, time):
    data = read(path)
    expect_equal("the point count", data.GetNumberOfPoints(), 8, path)
    expect_equal("the cells (verts, lines, polys)", cells_of(data), (0, 4, 0), path)
    if not close(field(data, "TIME", path), time):
        raise Mismatch(f"{path}: TIME differs from the snapshot time {time}")
    for name in ("width", "height"):
        if not close(field(data, name, path), ref[name]):
            raise Mismatch(f"{path}: field {name} is {field(data, name, path)}, the walls had {ref[name]}")
    expect_values("side", column(array(data, "side", path)), [0, 1, 2, 3], path)
    for name in ("position", "fn", "stress", "contacts"):
        expect_values(name, column(array(data, name, path)), ref[name], path, 1e-300)
    # velocity is a vector along each wall's axis: x for left and right, y for bottom and top.
    velocity = array(data, "velocity", path)
    expect_values("velocity along the axis", [component(velocity, c, c // 2) for c in range(4)], ref["velocity"],
                  path, 1e-300)
    # Each LINES cell spans the box side: its two ends lie on the wall's line.
    lines = data.GetLines()
    ids, offsets = lines.GetConnectivityArray(), lines.GetOffsetsArray()
    for c in range(4):
        begin, end = int(offsets.GetValue(c)), int(offsets.GetValue(c + 1))
        expect_equal(f"the point count of wall {c}", end - begin, 2, path)
        for m in range(begin, end):
            p = data.GetPoint(int(ids.GetValue(m)))
            if not close(p[c // 2], ref["position"][c]):
                raise Mismatch(f"{path}: wall {c} has a point at {p}, off its line {ref['position'][c]}")
    return f"4 walls, {int(sum(ref['contacts']))} wall contacts"


def check_contour(path, ref, time):
    data = read(path)
    n = ref["points"]
    expect_equal("the point count", data.GetNumberOfPoints(), n, path)
    expect_equal("the cells (verts, lines, polys)", cells_of(data), (0, n, 0), path)
    for name in ("sigma1", "sigma3", "area"):
        if not close(field(data, name, path), ref[name]):
            raise Mismatch(f"{path}: field {name} is {field(data, name, path)}, the contour had {ref[name]}")
    if not close(field(data, "TIME", path), time):
        raise Mismatch(f"{path}: TIME differs from the snapshot time {time}")
    if n == 0:
        return "no contour yet (before the first step)"
    force = array(data, "force", path)
    expect_values("force x", column(force, 0), ref["force_x"], path, 1e-300)
    expect_values("force y", column(force, 1), ref["force_y"], path, 1e-300)
    expect_values("owner", column(array(data, "owner", path)), ref["owner"], path)
    expect_values("segment start x", [data.GetPoint(k)[0] for k in range(n)], ref["start_x"], path)
    expect_values("segment start y", [data.GetPoint(k)[1] for k in range(n)], ref["start_y"], path)
    # One closed polyline: cell k joins point k to point k + 1, the last back to point 0.
    lines = data.GetLines()
    ids = lines.GetConnectivityArray()
    chain = [(int(ids.GetValue(2 * k)), int(ids.GetValue(2 * k + 1))) for k in range(n)]
    expect_equal("the segments' point ids", chain, [(k, (k + 1) % n) for k in range(n)], path)
    fx, fy = sum(ref["force_x"]), sum(ref["force_y"])
    return f"{n} contour segments, net pressure force ({fx:.2e}, {fy:.2e})"


def load_series(path):
    if not os.path.isfile(path):
        raise Mismatch(f"{path}: missing")
    with open(path) as f:
        try:
            s = json.load(f)
        except json.JSONDecodeError as e:
            raise Mismatch(f"{path}: not valid JSON ({e})")
    if s.get("file-series-version") != "1.0" or not isinstance(s.get("files"), list):
        raise Mismatch(f"{path}: not a ParaView file series (file-series-version 1.0 with a list of files)")
    return [(entry["name"], entry["time"]) for entry in s["files"]]


def check_reference(folder):
    with open(os.path.join(folder, "reference.json")) as f:
        ref = json.load(f)
    boundary_check = check_walls if ref["scene"] == "walls" else check_contour
    snapshots = ref["snapshots"]
    for snap in snapshots:
        t = snap["time"]
        for kind, check in (("bodies", check_bodies), ("contacts", check_contacts), ("boundary", boundary_check)):
            path = os.path.join(folder, snap[kind]["file"])
            print(f"  {path}: {check(path, snap[kind], t)}")
    for kind in ("bodies", "contacts", "boundary"):
        path = os.path.join(folder, ref["series"][kind])
        listed = load_series(path)
        expected = [(snap[kind]["file"], snap["time"]) for snap in snapshots]
        expect_equal("the file names", [name for name, _ in listed], [name for name, _ in expected], path)
        expect_values("the times", [time for _, time in listed], [time for _, time in expected], path)
        print(f"  {path}: {len(listed)} snapshots")


def check_series_folder(folder):
    series = sorted(f for f in os.listdir(folder) if f.endswith(".vtk.series"))
    if not series:
        raise Mismatch(f"{folder}: no .vtk.series file")
    for name in series:
        path = os.path.join(folder, name)
        listed = load_series(path)
        if not listed:
            raise Mismatch(f"{path}: lists no file")
        kinds = set()
        for file, time in listed:
            data = read(os.path.join(folder, file))
            if not close(field(data, "TIME", file), time):
                raise Mismatch(f"{file}: TIME {field(data, 'TIME', file)} differs from the series time {time}")
            verts, lines, polys = cells_of(data)
            if polys:
                kinds.add("bodies")
                array(data, "velocity", file)
            elif lines == 4 and data.GetCellData().GetArray("side") is not None:
                kinds.add("walls")
                array(data, "stress", file)
            elif lines or data.GetFieldData().GetArray("sigma1") is not None:
                kinds.add("contour")
            elif verts or data.GetNumberOfPoints() == 0:
                kinds.add("contacts")
            else:
                raise Mismatch(f"{file}: {data.GetNumberOfPoints()} points but no cells")
        if len(kinds) != 1:
            raise Mismatch(f"{path}: mixes files of kinds {sorted(kinds)}")
        print(f"  {path}: {len(listed)} snapshots of {kinds.pop()}, times {listed[0][1]:g} … {listed[-1][1]:g}")


def main(argv):
    if len(argv) < 3 or argv[1] not in ("--reference", "--series"):
        sys.exit(__doc__)
    vtkObject.GlobalWarningDisplayOff()  # reported through the observers above, with the file name
    try:
        for folder in argv[2:]:
            print(f"{folder}:")
            (check_reference if argv[1] == "--reference" else check_series_folder)(folder)
    except Mismatch as e:
        print(f"read_vtk_files.py: MISMATCH: {e}", file=sys.stderr)
        return 1
    print("read_vtk_files.py: every file read by VTK matches")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
