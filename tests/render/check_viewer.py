#!/usr/bin/env python3
"""viewer.html in headless Chromium, opened from a file:// URL, says what results.json says.

Runs a small job (a DH arm that turns, a mesh block and a capsule on its links, a fixed ball, a
hose with a bend limit it violates), then checks:
- the page's .glb (base64 in the page) is a well-formed glTF 2.0 binary: header, chunk lengths,
  every accessor inside its buffer view and every view inside the buffer, one cable line strip
  per page step, the worst step of the violated limit among the steps and its marker;
- Chromium (SwiftShader WebGL) prints no console message and the page reports no error;
- the WebGL canvas shows more than 1000 pixels of the run's world (bodies, cable) beyond the
  floor grid, and moving the time slider to another step changes more than 100 of them;
- switching the colour field from stress to bend utilisation recolours more than 100 pixels;
- a click where a section sample of the hose is drawn picks the hose, and the s and values the
  page shows there are results.json's for that s at that step (within 1e-6 relative): von Mises
  stress, curvature, axial strain, twist rate and bend utilisation (limit / bend radius).
Then `wiresim render DIR` writes the same viewer.html again, byte for byte, with the job gone.

usage: check_viewer.py WIRESIM WORKDIR
"""
import base64
import html
import json
import pathlib
import re
import shutil
import struct
import subprocess
import sys

JOB = """name: viewer check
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
    limits: {min_bend_radius: 100d}
solver: {init_steps: 4, weight_steps: 2}
render: {width: 160, height: 120, supersample: 1, every: 3, views: [iso], field: stress}
"""

CHROMIUM = ["chromium", "--headless=new", "--no-sandbox", "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader", "--enable-logging=stderr", "--v=0",
            "--window-size=800,600", "--virtual-time-budget=10000"]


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


def check_rel(name, got, want, rel=1e-6):
    if abs(got - want) > rel * abs(want) and abs(got - want) > 1e-30:
        fail("%s: the page shows %r, results.json holds %r" % (name, got, want))


def read_glb(page):
    """The page's .glb: its JSON, checked for a well-formed layout."""
    m = re.search(r'<script id="wiresim-glb" type="application/octet-stream">([^<]*)</script>',
                  page)
    if m is None:
        fail("viewer.html holds no #wiresim-glb script")
    glb = base64.b64decode(m.group(1))
    magic, version, length = struct.unpack_from("<4sII", glb, 0)
    if magic != b"glTF" or version != 2 or length != len(glb):
        fail("not a glTF 2.0 binary: %r version %d, length %d of %d" %
             (magic, version, length, len(glb)))
    json_length, json_type = struct.unpack_from("<I4s", glb, 12)
    if json_type != b"JSON" or json_length % 4 != 0:
        fail("the first chunk is not a padded JSON chunk")
    doc = json.loads(glb[20:20 + json_length])
    bin_length, bin_type = struct.unpack_from("<I4s", glb, 20 + json_length)
    if bin_type != b"BIN\0" or 28 + json_length + bin_length != len(glb):
        fail("the second chunk is not the BIN chunk filling the file")
    if doc["asset"]["version"] != "2.0" or doc["buffers"][0]["byteLength"] > bin_length:
        fail("asset version or buffer length wrong")
    sizes = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}
    for v in doc["bufferViews"]:
        if v["byteOffset"] + v["byteLength"] > doc["buffers"][0]["byteLength"]:
            fail("a buffer view runs past the buffer")
    for i, a in enumerate(doc["accessors"]):
        view = doc["bufferViews"][a["bufferView"]]
        if a["count"] * sizes[a["type"]] * 4 > view["byteLength"] or view["byteOffset"] % 4:
            fail("accessor %d does not fit its view" % i)
    return doc


def main():
    wiresim, work = sys.argv[1], pathlib.Path(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    (work / "block.stl").write_text(cube_stl(60))
    (work / "job.yaml").write_text(JOB)
    out = work / "out"
    run = subprocess.run([wiresim, "run", "-q", str(work / "job.yaml"), "-o", str(out)],
                         capture_output=True, text=True)
    if run.returncode != 1:  # the bend limit is violated
        fail("wiresim run exited %d, expected 1:\n%s%s" % (run.returncode, run.stdout, run.stderr))
    results = json.loads((out / "results.json").read_text())
    page = (out / "viewer.html").read_text()
    doc = read_glb(page)
    info = doc["extras"]["wiresim"]
    report = json.loads((out / "report.json").read_text())
    failed = [c for c in report["checks"] if c["status"] == "failed"]
    if [c["limit"] for c in failed] != ["min_bend_radius"]:
        fail("expected the bend limit alone to fail, report.json: %r" % failed)
    worst = failed[0]["step"]
    page_steps = [s["index"] for s in info["steps"]]
    if worst not in page_steps:
        fail("the worst step %d is not among the page's steps %r" % (worst, page_steps))
    if [(m["limit"], m["step"]) for m in info["markers"]] != [("min_bend_radius", worst)]:
        fail("markers %r, expected the bend limit's at step %d" % (info["markers"], worst))
    for s in info["steps"]:
        mesh = doc["meshes"][s["cables"][0]]["primitives"][0]
        if mesh["mode"] != 3 or doc["accessors"][mesh["attributes"]["POSITION"]]["count"] != 33:
            fail("step %d: the hose is not a line strip of 4 * 8 + 1 points" % s["index"])
    # Another step than the first, the worst, so that the slider moves.
    probe_sample = 18
    url = "file://%s?step=%d&probe=0:%d" % ((out / "viewer.html").resolve(), worst, probe_sample)
    chromium = subprocess.run(CHROMIUM + ["--dump-dom", url], capture_output=True, text=True,
                              timeout=120)
    if chromium.returncode != 0:
        fail("chromium exited %d:\n%s" % (chromium.returncode, chromium.stderr))
    for line in chromium.stderr.splitlines():
        if ":CONSOLE" in line or "Uncaught" in line:
            fail("console message: " + line)
    m = re.search(r'<pre id="wiresim-test">([^<]*)</pre>', chromium.stdout)
    if m is None or not m.group(1):
        fail("the page wrote no test outcome:\n" + chromium.stdout[-2000:])
    test = json.loads(html.unescape(m.group(1)))
    keys = ("steps", "first", "step", "changed", "field")
    print("page: %s" % json.dumps({k: test[k] for k in keys}))
    if test["errors"]:
        fail("page errors: %r" % test["errors"])
    if test["first"]["pixels"] <= 1000 or test["step"]["pixels"] <= 1000:
        fail("too few pixels of the world drawn: %r, %r" % (test["first"], test["step"]))
    if test["step"]["step"] != worst or test["first"]["step"] == worst:
        fail("the slider did not go from another step to step %d: %r" % (worst, test))
    if test["changed"] <= 100:
        fail("moving the slider changed %d pixels" % test["changed"])
    hit = test["probe"]["hit"]
    if hit is None or hit["name"] != "hose" or hit["step"] != worst:
        fail("the click at the hose's sample %d picked %r" % (probe_sample, hit))
    print("click: %s" % json.dumps(hit))
    if abs(hit["sample"] - probe_sample) > 1:
        fail("the click picked sample %d, not next to %d" % (hit["sample"], probe_sample))
    step = results["steps"][worst]
    sections = step["cables"][0]["sections"]
    at = min(sections, key=lambda x: abs(x["s"] - hit["s"]))
    check_rel("s", hit["s"], at["s"])
    check_rel("stress", hit["values"]["stress"], at["stress_max"])
    check_rel("curvature", hit["values"]["curvature"], at["curvature"])
    check_rel("axial_strain", hit["values"]["axial_strain"], at["axial_strain"])
    check_rel("twist_rate", hit["values"]["twist_rate"], at["twist_rate"])
    bend_limit = results["cables"][0]["limits"]["min_bend_radius"]
    want = 0.0 if at["bend_radius"] is None else bend_limit / at["bend_radius"]
    check_rel("bend_utilisation", hit["values"]["bend_utilisation"], want)
    if test["field"]["key"] != "bend_utilisation" or test["field"]["changed"] <= 100:
        fail("switching from stress to the next field changed too little: %r" % test["field"])
    if "%.4f m" % at["s"] not in test["probe"]["shown"]:
        fail("the page does not show s = %.4f m: %r" % (at["s"], test["probe"]["shown"]))
    # From the results alone.
    (work / "job.yaml").unlink()
    (work / "block.stl").unlink()
    again = subprocess.run([wiresim, "render", str(out)], capture_output=True, text=True)
    if again.returncode != 0:
        fail("wiresim render exited %d:\n%s" % (again.returncode, again.stderr))
    if (out / "viewer.html").read_text() != page:
        fail("wiresim render wrote another viewer.html")
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
