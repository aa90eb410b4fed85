"""Writes sample cases for the cohort workflow: the project's phantoms and their case list.

    make_samples.py FOLDER [--tool flowcenterline] [--phantoms y,straight,...] [--no-broken]

FOLDER gets one STL per phantom (`flowcenterline phantom NAME`), cases.csv
listing them with the endpoints the tool printed, and, unless --no-broken, a
case whose input is not an STL at all, so that the cohort page shows how a
failed case appears.
"""
import argparse
import os
import subprocess

PHANTOMS = "y,straight,stenosis,torus,helix,trifurcation"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder")
    parser.add_argument("--tool", default="flowcenterline")
    parser.add_argument("--phantoms", default=PHANTOMS)
    parser.add_argument("--no-broken", action="store_true")
    arguments = parser.parse_args()
    os.makedirs(arguments.folder, exist_ok=True)
    lines = ["# Sample cases: the project's phantoms (flowcenterline phantom NAME).",
             "case,input,inlet,outlets,options"]
    for name in arguments.phantoms.split(","):
        printed = subprocess.run([arguments.tool, "phantom", name, "-o", os.path.join(arguments.folder, name + ".stl")],
                                 check=True, capture_output=True, text=True).stdout.split()
        inlet = printed[printed.index("--inlet") + 1]
        outlets = [printed[k + 1] for k, word in enumerate(printed) if word == "--outlet"]
        lines.append(f'{name},{name}.stl,"{inlet}","{";".join(outlets)}",')
    if not arguments.no_broken:
        with open(os.path.join(arguments.folder, "broken.stl"), "w") as stream:
            stream.write("solid broken\nthis is not a triangle\n")
        lines.append("# broken on purpose: its failure is listed on the cohort page, the others go on")
        lines.append('broken,broken.stl,"0,0,0","0,0,30",')
    with open(os.path.join(arguments.folder, "cases.csv"), "w") as stream:
        stream.write("\n".join(lines) + "\n")
    print(os.path.join(arguments.folder, "cases.csv"))


if __name__ == "__main__":
    main()
