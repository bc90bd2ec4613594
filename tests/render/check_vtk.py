#!/usr/bin/env python3
"""The ParaView export loads in VTK and says what results.json says.

Runs a small job (a DH arm that turns, a mesh block on its first link, a fixed ball, a cable
with bend and twist limits) with `render: {vtk: true}`, then reads DIR/vtk/ with VTK's own XML
reader (Debian's python3-vtk9; VTK 9.1 has no .pvd reader, so the collection is read as the XML
it is): every step of the collection at the time results.json gives it, the cable's point count
(4 per element and the last node), its s, von Mises stress and bend utilisation against the
section samples, its points at the nodes against the stored node positions, the block's
triangles. Then `wiresim export DIR --vtk` writes the same files again, byte for byte.

usage: check_vtk.py WIRESIM WORKDIR
"""
import json
import math
import pathlib
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

JOB = """name: vtk check
units: {angle: deg, length: mm}
robot:
  joints:
    - {name: J1, d: 500, limits: [-90, 90], max_speed: 90}
    - {name: J2, type: prismatic, a: 300, alpha: 90, limits: [0, 500]}
bodies:
  - {name: floor, plane: {normal: [0, 0, 1]}}
  - {name: arm, link: 1, capsule: {p0: [0, 0, -400], p1: [0, 0, 0], radius: 60}}
  - {name: block, link: 1, mesh: {file: block.stl, position: [0, 200, -150]}}
  - {name: ball, sphere: {center: [860, 260, 440], radius: 60}}
trajectory:
  waypoints:
    - {time: 0, joints: [0, 100]}
    - {time: 2, joints: [45, 200]}
  steps: 8
  max_joint_increment: 10
cables:
  - name: hose
    length: 2000
    radius: 10
    youngs_modulus: 1.0e9
    weight_per_length: 5
    elements: 8
    attachments:
      - {name: pin, link: 1, position: [0, -80, -200]}
      - {name: tool, link: 2, position: [0, 0, 100], tangent: [0, 0, 1]}
    contact: {bodies: [arm, floor]}
    limits: {min_bend_radius: 10d, max_twist_rate: 90}
solver: {init_steps: 4, weight_steps: 2}
render: {enabled: false, every: 3, vtk: true}
"""


def cube_stl(h):
    corners = [((i & 1) and h or -h, (i & 2) and h or -h, (i & 4) and h or -h) for i in range(8)]
    faces = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
             (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    out = ["solid cube"]
    for f in faces:
        out.append("facet normal 0 0 0\nouter loop")
        out += ["vertex %g %g %g" % corners[c] for c in f]
        out.append("endloop\nendfacet")
    return "\n".join(out + ["endsolid cube\n"])


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def check_close(name, got, want, rel=1e-12):
    if len(got) != len(want):
        fail("%s: %d values, expected %d" % (name, len(got), len(want)))
    for i, (g, w) in enumerate(zip(got, want)):
        if abs(g - w) > rel * max(abs(w), 1e-300) and abs(g - w) > 1e-300:
            fail("%s[%d]: %r, expected %r" % (name, i, g, w))


def values(array):
    """A VTK data array's values (no numpy: python3-vtk9 does not pull it in)."""
    if array is None:
        return None
    return [array.GetValue(i) for i in range(array.GetNumberOfValues())]


def points(poly):
    return [poly.GetPoint(i) for i in range(poly.GetNumberOfPoints())]


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    if reader.GetErrorCode() != 0:
        fail("%s: VTK cannot read it" % path)
    return reader.GetOutput()


def main():
    wiresim, work = sys.argv[1], pathlib.Path(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    (work / "block.stl").write_text(cube_stl(60))
    (work / "job.yaml").write_text(JOB)
    out = work / "out"
    run = subprocess.run([wiresim, "run", "-q", str(work / "job.yaml"), "-o", str(out)],
                         capture_output=True, text=True)
    if run.returncode not in (0, 1):  # 1: a limit is violated, everything written
        fail("wiresim run exited %d:\n%s%s" % (run.returncode, run.stdout, run.stderr))
    results = json.loads((out / "results.json").read_text())
    steps = results["steps"]
    motion = [s for s in steps if s["phase"] == "motion"]
    every = results["render"]["every"]
    exported = [s for k, s in enumerate(motion) if k % every == 0 or k + 1 == len(motion)]

    collection = ET.parse(out / "vtk" / "wiresim.pvd").getroot()
    if collection.get("type") != "Collection":
        fail("wiresim.pvd is not a VTK collection")
    datasets = collection.find("Collection").findall("DataSet")
    times = sorted({float(d.get("timestep")) for d in datasets})
    check_close("timesteps", times, [s["time"] for s in exported], rel=0.0)
    by_time = {}
    for d in datasets:
        by_time.setdefault(float(d.get("timestep")), {})[d.get("part")] = d.get("file")

    cable = results["cables"][0]
    limit = cable["limits"]["min_bend_radius"]
    world = results["world"]
    block = next(b for b in world["bodies"] if b["name"] == "block")
    block_triangles = world["meshes"][block["mesh"]]["triangles"]
    for step in exported:
        files = by_time[step["time"]]
        if set(files) != {"0", "1", "2"}:
            fail("t = %r: parts %s, expected cables, moving bodies, fixed bodies" %
                 (step["time"], sorted(files)))
        poly = read_vtp(out / "vtk" / files["0"])
        sections = step["cables"][0]["sections"]
        if poly.GetNumberOfPoints() != 4 * cable["elements"] + 1:
            fail("%s: %d points, expected %d" % (files["0"], poly.GetNumberOfPoints(),
                                                 4 * cable["elements"] + 1))
        if poly.GetNumberOfLines() != 1:
            fail("%s: %d lines, expected 1" % (files["0"], poly.GetNumberOfLines()))
        data = poly.GetPointData()
        check_close("s", values(data.GetArray("s")), [x["s"] for x in sections])
        check_close("stress_max", values(data.GetArray("stress_max")),
                    [x["stress_max"] for x in sections])
        check_close("bend_utilisation", values(data.GetArray("bend_utilisation")),
                    [limit / x["bend_radius"] if x["bend_radius"] else 0.0 for x in sections])
        if data.GetArray("twist_rate") is None:
            fail("no twist_rate for the rod with torsion")
        at = points(poly)
        for e, node in enumerate(step["cables"][0]["nodes"]):
            check_close("node %d" % e, at[4 * e], node, rel=1e-12)
        bodies = read_vtp(out / "vtk" / files["1"])
        # The moving bodies: the arm's capsule and the block's 12 triangles.
        body = values(bodies.GetCellData().GetArray("body"))
        index = world["bodies"].index(block)
        if sum(1 for b in body if b == index) != block_triangles:
            fail("%s: the block has %d triangles, its mesh %d" %
                 (files["1"], sum(1 for b in body if b == index), block_triangles))
    fixed = read_vtp(out / "vtk" / "world.vtp")
    ball = world["bodies"].index(next(b for b in world["bodies"] if b["name"] == "ball"))
    centre = [0.86, 0.26, 0.44]
    for p in points(fixed):
        if abs(math.dist(p, centre) - 0.06) > 1e-6:
            fail("world.vtp: a ball point %s is %g m from the centre, not 0.06" %
                 (list(p), math.dist(p, centre)))
    if set(values(fixed.GetCellData().GetArray("body"))) != {ball}:
        fail("world.vtp holds other bodies than the ball")

    before = {p.name: p.read_bytes() for p in (out / "vtk").iterdir()}
    shutil.rmtree(out / "vtk")
    export = subprocess.run([wiresim, "export", str(out), "--vtk"], capture_output=True, text=True)
    if export.returncode != 0:
        fail("wiresim export exited %d:\n%s%s" % (export.returncode, export.stdout, export.stderr))
    after = {p.name: p.read_bytes() for p in (out / "vtk").iterdir()}
    if after != before:
        differ = sorted(set(after) ^ set(before)) or "same names, other contents"
        fail("wiresim export wrote other files than the run: %s" % differ)
    print("ok: %d steps, %d files" % (len(exported), len(after)))


if __name__ == "__main__":
    main()
