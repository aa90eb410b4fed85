"""The cohort step: every branch's measurements across cases, and a page of plots.

    cohort.py --cases-folder OUT/cases --output OUT/cohort --names CASE... --inputs INPUT...

Reads OUT/cases/CASE/extract/{status.json,measurements.csv,tree.json} and
OUT/cases/CASE/report/status.json, and writes into OUT/cohort:
  branches.csv         one row per branch per case: case, input, measurements.csv's columns,
                       stenosis_percent (the largest stenosis of an inlet-outlet path whose
                       narrowest point lies on the branch; empty for none)
  branches.tsv         the same table tab-separated, with branches.schema.tsv: a table 3D Slicer
                       loads (column types and units)
  cases.csv            case, input, status, stage, exit_status, error, branches
  length.svg, tortuosity.svg, min-radius.svg, stenosis.svg   distributions across the cohort
  index.html           the plots, the failed cases with exit status and error, links to each report
Nothing here depends on when or where the cases ran: the same cases give the same bytes.
"""
import argparse
import csv
import html
import io
import json
import math
import os

PLOTS = [
    ("length", "length_mm", "branch length", "mm"),
    ("tortuosity", "tortuosity", "tortuosity (length / chord - 1)", ""),
    ("min-radius", "min_radius_mm", "minimum radius (inscribed sphere)", "mm"),
    ("stenosis", "stenosis_percent", "stenosis (diameter reduction)", "%"),
]


def read_json(path):
    try:
        with open(path) as stream:
            return json.load(stream)
    except (OSError, ValueError):
        return None


def number(text):
    return repr(float(text)) if text not in (None, "") else ""


def collect(cases_folder, names, inputs):
    cases, rows, columns = [], [], []
    for name, source in zip(names, inputs):
        folder = os.path.join(cases_folder, name)
        extracted = read_json(os.path.join(folder, "extract", "status.json")) or \
            {"status": "failed", "exit_status": -1, "error": "no extract status (the job did not finish)"}
        reported = read_json(os.path.join(folder, "report", "status.json")) or \
            {"status": "failed", "exit_status": -1, "error": "no report status"}
        case = {"case": name, "input": source, "branches": 0}
        if extracted["status"] != "ok":
            case.update(status=extracted["status"], stage="extract", exit_status=extracted["exit_status"],
                        error=extracted["error"])
        elif reported["status"] not in ("ok", "skipped"):
            case.update(status="report-" + reported["status"], stage="report",
                        exit_status=reported["exit_status"], error=reported["error"])
        else:
            case.update(status="ok", stage="", exit_status=0, error="")
        case["report"] = os.path.join("..", "cases", name, "report", "index.html") \
            if reported["status"] == "ok" else ""
        if extracted["status"] == "ok":
            stenosis = {}
            tree = read_json(os.path.join(folder, "extract", "tree.json")) or {}
            for path in tree.get("paths", []):
                found = path.get("stenosis") or {}
                if found.get("valid") and found.get("branch_id") is not None:
                    branch = str(found["branch_id"])
                    value = float(found["percent_diameter_reduction"])
                    stenosis[branch] = max(value, stenosis.get(branch, value))
            with open(os.path.join(folder, "extract", "measurements.csv"), newline="") as stream:
                for row in csv.DictReader(stream):
                    for column in row:
                        if column not in columns:
                            columns.append(column)
                    row["stenosis_percent"] = repr(stenosis[row["branch_id"]]) if row["branch_id"] in stenosis else ""
                    rows.append({"case": name, "input": source, **row})
                    case["branches"] += 1
        cases.append(case)
    return cases, rows, ["case", "input"] + columns + ["stenosis_percent"]


def table_text(rows, columns, delimiter):
    stream = io.StringIO()
    writer = csv.writer(stream, delimiter=delimiter, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow([row.get(column, "") for column in columns])
    return stream.getvalue()


def schema_text(columns):
    """Slicer's table schema (vtkMRMLTableStorageNode): type and unit per column."""
    lines = ["columnName\ttype\tunitLabel\tlongName"]
    for column in columns:
        if column in ("case", "input", "end_outlet_name"):
            kind = "string"
        elif column in ("branch_id", "parent_branch_id", "end_outlet_id", "number_of_points"):
            kind = "int"
        else:
            kind = "double"
        unit = "mm" if column.endswith("_mm") else "1/mm" if column.endswith("_per_mm") else \
            "%" if column.endswith("_percent") else ""
        lines.append(f"{column}\t{kind}\t{unit}\t{column.replace('_', ' ')}")
    return "\n".join(lines) + "\n"


def histogram_svg(values, title, unit):
    """A histogram as a small standalone SVG (no plotting library needed)."""
    width, height, left, right, top, bottom = 420, 260, 48, 16, 30, 44
    plot_w, plot_h = width - left - right, height - top - bottom
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="11">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{width / 2}" y="18" text-anchor="middle" font-size="13">{html.escape(title)} '
           f'(n = {len(values)})</text>']
    if not values:
        out.append(f'<text x="{width / 2}" y="{height / 2}" text-anchor="middle">no values</text></svg>\n')
        return "\n".join(out)
    low, high = min(values), max(values)
    bins = max(5, min(20, int(math.ceil(math.sqrt(len(values))))))
    if high <= low:
        low, high, bins = low - 0.5 * (abs(low) or 1), high + 0.5 * (abs(high) or 1), 1
    counts = [0] * bins
    for value in values:
        counts[min(bins - 1, int((value - low) / (high - low) * bins))] += 1
    peak = max(counts)
    bar_w = plot_w / bins
    for k, count in enumerate(counts):
        bar_h = plot_h * count / peak
        out.append(f'<rect x="{left + k * bar_w + 1:.1f}" y="{top + plot_h - bar_h:.1f}" width="{bar_w - 2:.1f}" '
                   f'height="{bar_h:.1f}" fill="#4a7ab5"><title>{count}</title></rect>')
    out.append(f'<line x1="{left}" y1="{top + plot_h}" x2="{left + plot_w}" y2="{top + plot_h}" stroke="black"/>')
    out.append(f'<line x1="{left}" y1="{top}" x2="{left}" y2="{top + plot_h}" stroke="black"/>')
    for k in range(5):
        x = left + plot_w * k / 4
        out.append(f'<text x="{x:.1f}" y="{top + plot_h + 14}" text-anchor="middle">{low + (high - low) * k / 4:.3g}</text>')
    out.append(f'<text x="{left - 6}" y="{top + 4}" text-anchor="end">{peak}</text>')
    out.append(f'<text x="{left - 6}" y="{top + plot_h}" text-anchor="end">0</text>')
    label = html.escape(title + (f" [{unit}]" if unit else ""))
    out.append(f'<text x="{left + plot_w / 2}" y="{height - 8}" text-anchor="middle">{label}</text>')
    out.append(f'<text x="14" y="{top + plot_h / 2}" text-anchor="middle" transform="rotate(-90 14 {top + plot_h / 2})">'
               'branches</text>')
    out.append("</svg>\n")
    return "\n".join(out)


def page_html(cases, rows):
    failed = [case for case in cases if case["status"] != "ok"]
    e = html.escape
    out = ["<!DOCTYPE html>", '<html><head><meta charset="utf-8"><title>Cohort: flow centerlines</title>',
           "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
           "td,th{border:1px solid #bbb;padding:2px 8px;text-align:left}img{margin:4px}</style></head><body>",
           "<h1>Cohort: flow centerlines</h1>",
           f"<p>{len(cases)} cases: {len(cases) - len(failed)} done, {len(failed)} failed; "
           f"{len(rows)} branches. Table: <a href=\"branches.csv\">branches.csv</a> "
           "(<a href=\"branches.tsv\">branches.tsv</a> with its schema, for 3D Slicer), "
           "<a href=\"cases.csv\">cases.csv</a>.</p>", "<h2>Distributions</h2><p>"]
    for name, _, title, _ in PLOTS:
        out.append(f'<img src="{name}.svg" alt="{e(title)}">')
    out.append("</p><h2>Failed cases</h2>")
    if failed:
        out.append("<table><tr><th>case</th><th>input</th><th>stage</th><th>status</th>"
                   "<th>exit status</th><th>error</th></tr>")
        for case in failed:
            out.append(f"<tr><td>{e(case['case'])}</td><td>{e(case['input'])}</td><td>{e(case['stage'])}</td>"
                       f"<td>{e(case['status'])}</td><td>{case['exit_status']}</td><td>{e(case['error'])}</td></tr>")
        out.append("</table>")
    else:
        out.append("<p>none</p>")
    out.append("<h2>Cases</h2><table><tr><th>case</th><th>status</th><th>branches</th><th>report</th></tr>")
    for case in cases:
        link = f'<a href="{e(case["report"])}">report</a>' if case["report"] else ""
        out.append(f"<tr><td>{e(case['case'])}</td><td>{e(case['status'])}</td><td>{case['branches']}</td>"
                   f"<td>{link}</td></tr>")
    out.append("</table></body></html>\n")
    return "\n".join(out)


def write(text, path):
    temporary = path + ".partial"
    with open(temporary, "w", newline="") as stream:
        stream.write(text)
    os.replace(temporary, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cases-folder", required=True)
    parser.add_argument("--output", required=True)
    parser.add_argument("--names", nargs="+", required=True)
    parser.add_argument("--inputs", nargs="+", required=True)
    arguments = parser.parse_args()
    if len(arguments.names) != len(arguments.inputs):
        parser.error("--names and --inputs differ in length")
    cases, rows, columns = collect(arguments.cases_folder, arguments.names, arguments.inputs)
    os.makedirs(arguments.output, exist_ok=True)
    write(table_text(rows, columns, ","), os.path.join(arguments.output, "branches.csv"))
    write(table_text(rows, columns, "\t"), os.path.join(arguments.output, "branches.tsv"))
    write(schema_text(columns), os.path.join(arguments.output, "branches.schema.tsv"))
    case_columns = ["case", "input", "status", "stage", "exit_status", "error", "branches"]
    write(table_text(cases, case_columns, ","), os.path.join(arguments.output, "cases.csv"))
    for name, column, title, unit in PLOTS:
        values = [float(row[column]) for row in rows if row.get(column, "") not in ("", None)]
        values = [value for value in values if math.isfinite(value)]
        write(histogram_svg(values, title, unit), os.path.join(arguments.output, f"{name}.svg"))
    write(page_html(cases, rows), os.path.join(arguments.output, "index.html"))
    failed = sum(case["status"] != "ok" for case in cases)
    print(f"cohort: {len(cases)} cases, {failed} failed, {len(rows)} branches -> {arguments.output}")


if __name__ == "__main__":
    main()
