"""FlowCenterlineCLI run exactly as 3D Slicer runs a CLI module.

Slicer reads `CLI --xml`, builds the command line from that description (the
flags of the parameters given, a boolean's flag only when true, the indexed
parameters last in index order, files of the types listed), runs it in a
process of its own and shows <filter-progress> lines as progress. This test
does the same on the Y phantom, then with an endpoint nowhere near the vessel.

usage: SlicerCLIRun.py CLI FLOWCENTERLINE WORKDIR [ModuleDescription.xsd]
"""
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

cli, tool, work = sys.argv[1:4]
xsd = sys.argv[4] if len(sys.argv) > 4 and sys.argv[4] else ""


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

# The description: well-formed, every parameter typed, defaults filled in.
xml = subprocess.run([cli, "--xml"], capture_output=True, text=True, check=True).stdout
if "@" in xml:
    fail("a default placeholder was not filled in")
with open(os.path.join(work, "description.xml"), "w") as stream:
    stream.write(xml)
root = ET.fromstring(xml)
if root.tag != "executable":
    fail("the root element is " + root.tag)
if xsd and os.path.exists(xsd) and shutil.which("xmllint"):
    # SlicerExecutionModel's schema as published declares enumerationType's
    # "hidden" attribute a second time, after its complexContent (paramType,
    # which it extends, has it already): XSD 1.0, and so xmllint, rejects
    # that. The repeat is dropped; nothing else changes.
    with open(xsd) as stream:
        schema = stream.read()
    schema = re.sub(r'(</xsd:complexContent>)\s*<xsd:attribute name="hidden" type="xsd:boolean"/>(\s*</xsd:complexType>)',
                    r'\1\2', schema)
    # Its point file type has no <channel>, which Slicer's CLI logic needs to
    # write the point list and pass its flag (Slicer's own CLIs, e.g.
    # ExecutionModelTour, give one): allowed here as the last child.
    schema = re.sub(r'(<xsd:complexType name="typedPointType" >\s*<xsd:complexContent>\s*<xsd:extension base="pointType">)',
                    r'\1<xsd:sequence><xsd:element name="channel" minOccurs="0"><xsd:simpleType>'
                    r'<xsd:restriction base="xsd:string"><xsd:enumeration value="input"/><xsd:enumeration value="output"/>'
                    r'</xsd:restriction></xsd:simpleType></xsd:element></xsd:sequence>', schema)
    fixed = os.path.join(work, "ModuleDescription.xsd")
    with open(fixed, "w") as stream:
        stream.write(schema)
    check = subprocess.run(["xmllint", "--noout", "--schema", fixed, os.path.join(work, "description.xml")],
                           capture_output=True, text=True)
    print(check.stderr.strip())
    if check.returncode != 0:
        fail("the description does not validate against " + xsd)
else:
    print("note: no ModuleDescription.xsd given (FLOWCENTERLINE_SEM_XSD) or no xmllint: schema not checked")

parameters = {}
for group in root.findall("parameters"):
    for element in group:
        if element.tag in ("label", "description"):
            continue
        name = element.findtext("name")
        parameters[name] = {
            "type": element.tag,
            "flag": element.findtext("longflag"),
            "index": element.findtext("index"),
            "channel": element.findtext("channel") or "input",
            "default": element.findtext("default"),
            "extensions": (element.get("fileExtensions") or "").split(","),
        }
        if element.tag == "table" and element.get("type") not in (None, "color"):
            fail("table %s: Slicer's parser takes no type but \"color\"" % name)
for name in ("inputSurface", "endpoints", "centerlineModel", "measurementsTable"):
    if name not in parameters:
        fail("no parameter " + name)
for name, parameter in parameters.items():
    if parameter["index"] is None and not parameter["flag"]:
        fail(name + " has neither an index nor a flag")
    # What Slicer's ModuleDescriptionParser accepts (the schema allows more):
    # a parameter it rejects makes the whole description fail to load.
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name):
        fail("parameter name %r: Slicer accepts only letters, digits and _" % name)
    if parameter["flag"] and not re.fullmatch(r"--[A-Za-z_][A-Za-z0-9_]*", parameter["flag"]):
        fail("long flag %r of %s: Slicer accepts only letters, digits and _" % (parameter["flag"], name))


def command_line(values):
    """Slicer's order: flags first (as given), indexed parameters last."""
    arguments = [cli]
    for name, value in values.items():
        parameter = parameters[name]
        if parameter["index"] is not None:
            continue
        if parameter["type"] == "boolean":
            if value:
                arguments.append(parameter["flag"])
        else:
            arguments += [parameter["flag"], str(value)]
    indexed = sorted((int(p["index"]), n) for n, p in parameters.items() if p["index"] is not None)
    arguments += [str(values[name]) for _, name in indexed]
    return arguments


# The inputs, as Slicer writes them: the model in the first listed format, the
# point list as a Markups JSON file (inlet unselected).
surface = os.path.join(work, "input" + parameters["inputSurface"]["extensions"][0])
ends = subprocess.run([tool, "phantom", "y", "-o", surface], capture_output=True, text=True, check=True).stdout.split()
points = [ends[i + 1] for i in range(0, len(ends), 2)]


def point_list(path, positions):
    """A point list as Slicer writes one for a pointfile parameter with no
    fileExtensions: .fcsv, in the description's coordinate system (LPS)."""
    lines = ["# Markups fiducial file version = 5.2", "# CoordinateSystem = LPS",
             "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID"]
    for k, text in enumerate(positions):
        x, y, z = (float(v) for v in text.split(","))
        lines.append("vtkMRMLMarkupsFiducialNode_%d,%g,%g,%g,0,0,0,1,1,%d,0,F-%d,," % (k, x, y, z, k != 0, k + 1))
    with open(path, "w") as stream:
        stream.write("\n".join(lines) + "\n")


endpoints = os.path.join(work, "endpoints.fcsv")
point_list(endpoints, points)
centerline = os.path.join(work, "centerline" + parameters["centerlineModel"]["extensions"][0])
table = os.path.join(work, "measurements" + parameters["measurementsTable"]["extensions"][0])
values = {"inputSurface": surface, "endpoints": endpoints, "centerlineModel": centerline, "measurementsTable": table,
          "noIntersectionCheck": False, "levels": parameters["levels"]["default"]}
arguments = command_line(values)
print("running: " + " ".join(arguments))
run = subprocess.run(arguments, capture_output=True, text=True, timeout=600)
print(run.stderr.strip())
if run.returncode != 0:
    fail("exit status %d" % run.returncode)
progress = [float(v) for v in re.findall(r"<filter-progress>([0-9.eE+-]+)</filter-progress>", run.stdout)]
if "<filter-start>" not in run.stdout or "<filter-end>" not in run.stdout:
    fail("no <filter-start> / <filter-end>")
if len(progress) < 5 or any(b < a - 1e-9 for a, b in zip(progress, progress[1:])) or not 0 <= progress[0] <= progress[-1] <= 1:
    fail("progress lines: %s" % progress)
print("%d progress lines, %.3f to %.3f" % (len(progress), progress[0], progress[-1]))
with open(centerline, "rb") as stream:
    text = stream.read()
if b'type="PolyData"' not in text or b'"Radius"' not in text:
    fail("the centerline model is not a VTK PolyData file with Radius")
with open(table) as stream:
    rows = [line for line in stream.read().splitlines() if line.strip()]
if len(rows) != 4:  # header and the three branch segments of the Y
    fail("measurements: %d rows" % len(rows))
print("centerline and a measurement table of %d branches" % (len(rows) - 1))

# The paper's variant through its boolean flag and q': it runs, and it is
# used (the centerline differs from the default one).
paper_centerline = os.path.join(work, "paper-centerline.vtp")
paper_table = os.path.join(work, "paper-measurements.csv")
paper = dict(values, centerlineModel=paper_centerline, measurementsTable=paper_table, retetrahedralize=True, minQuality=0.2)
run = subprocess.run(command_line(paper), capture_output=True, text=True, timeout=600)
if run.returncode != 0:
    print(run.stderr.strip())
    fail("--retetrahedralize --min_quality 0.2: exit status %d" % run.returncode)
with open(paper_centerline, "rb") as stream:
    if stream.read() == text:
        fail("--retetrahedralize --min_quality 0.2 gave the default centerline")
print("the paper's variant (--retetrahedralize --min_quality 0.2) runs and differs from the default")

# An endpoint nowhere near the vessel: exit status 2, a message naming it, no output.
bad_endpoints = os.path.join(work, "far.fcsv")
point_list(bad_endpoints, points + ["500,500,500"])
bad_centerline = os.path.join(work, "bad-centerline.vtp")
bad_table = os.path.join(work, "bad-measurements.csv")
values.update({"endpoints": bad_endpoints, "centerlineModel": bad_centerline, "measurementsTable": bad_table})
run = subprocess.run(command_line(values), capture_output=True, text=True, timeout=600)
print(run.stderr.strip())
if run.returncode != 2 or "500.00" not in run.stderr:
    fail("bad endpoint: exit status %d" % run.returncode)
if os.path.exists(bad_centerline) or os.path.exists(bad_table):
    fail("a failed run wrote its outputs")
print("1 passed, 0 failed")
