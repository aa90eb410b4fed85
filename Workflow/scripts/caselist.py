"""The case list of `flowcenterline batch`, read as BatchCommand.cxx reads it.

CSV (RFC 4180): columns input,inlet,outlets,options, or a header line naming
them, optionally with a `case` column for the case's folder name. Blank lines
and lines starting with '#' are skipped; relative inputs are relative to the
list. Case names are the folder names batch gives: the case (or the input's
stem) with anything but letters, digits, '-', '_' and '.' made '_', made
unique with -2, -3, ...
"""
import os
import re

COLUMNS = ("case", "input", "inlet", "outlets", "options")
EXTENSIONS = (".seg.nrrd", ".nii.gz", ".vtp", ".stl", ".obj", ".ply", ".nrrd", ".nhdr", ".nii", ".mha", ".mhd")


class CaseListError(ValueError):
    pass


def read_records(path):
    """(first line, fields) per record, as BatchCommand's ReadCsv."""
    try:
        with open(path, "rb") as stream:
            text = stream.read().decode("utf-8")
    except OSError as error:
        raise CaseListError(f"{path}: the case list cannot be read ({error.strerror})")
    records, fields, field = [], [], ""
    quoted = was_quoted = False
    line_start = True
    line = record_line = 1

    def end_field():
        nonlocal field, was_quoted
        fields.append(field if was_quoted else field.strip(" \t\r\n"))
        field, was_quoted = "", False

    def end_record():
        nonlocal fields
        blank = len(fields) == 0 and field.strip(" \t\r\n") == "" and not was_quoted
        end_field()
        if not blank:
            records.append((record_line, fields))
        fields = []

    i = 0
    while i < len(text):
        c = text[i]
        if line_start and not quoted and c == "#":
            while i < len(text) and text[i] != "\n":
                i += 1
            line += 1
            record_line = line
            i += 1
            continue
        line_start = False
        if quoted:
            if c == '"' and text[i + 1:i + 2] == '"':
                field += '"'
                i += 1
            elif c == '"':
                quoted = False
            else:
                line += c == "\n"
                field += c
        elif c == '"' and field.strip(" \t\r\n") == "":
            field, quoted, was_quoted = "", True, True
        elif c == ",":
            end_field()
        elif c == "\n":
            end_record()
            line += 1
            record_line = line
            line_start = True
        elif c != "\r" and not (was_quoted and c in " \t"):
            if was_quoted:
                raise CaseListError(f"{path}:{line}: text after a closing quote")
            field += c
        i += 1
    if quoted:
        raise CaseListError(f"{path}:{record_line}: a quoted field is not closed")
    if field or fields or was_quoted:
        end_record()
    return records


def folder_name(text):
    name = text.replace("\\", "/").rsplit("/", 1)[-1]
    for extension in EXTENSIONS:
        if len(name) > len(extension) and name.lower().endswith(extension):
            name = name[: -len(extension)]
            break
    name = re.sub(r"[^A-Za-z0-9_.-]", "_", name)
    return "case" if name in ("", ".", "..") else name


def read_case_list(path):
    """An ordered dict name -> {input, inlet, outlets, options, row}."""
    records = read_records(path)
    columns = ["input", "inlet", "outlets", "options"]
    first = 0
    if records and records[0][1] and records[0][1][0].lower() in ("input", "case"):
        columns = []
        for column in records[0][1]:
            if column.lower() not in COLUMNS:
                raise CaseListError(f"{path}:{records[0][0]}: unknown column '{column}' "
                                    "(columns: case, input, inlet, outlets, options)")
            columns.append(column.lower())
        first = 1
    folder = os.path.dirname(path)
    cases = {}
    for row, fields in records[first:]:
        where = f"{path}:{row}"
        if len(fields) > len(columns):
            raise CaseListError(f"{where}: {len(fields)} fields, but the list has {len(columns)} columns "
                                '(quote fields holding commas: "X,Y,Z")')
        values = dict(zip(columns, fields))
        source = values.get("input", "")
        if not source:
            raise CaseListError(f"{where}: no input file")
        if not os.path.isabs(source) and folder:
            source = os.path.join(folder, source)
        options = values.get("options", "").split()
        if "-o" in options or "--output" in options:
            raise CaseListError(f"{where}: options must not name the output (the workflow gives each case its folder)")
        name = folder_name(values.get("case") or values["input"])
        base, k = name, 2
        while name in cases:
            name, k = f"{base}-{k}", k + 1
        cases[name] = {
            "row": row,
            "input": os.path.abspath(source),
            "inlet": values.get("inlet", ""),
            "outlets": [p.strip() for p in values.get("outlets", "").split(";") if p.strip()],
            "options": options,
        }
    if not cases:
        raise CaseListError(f"{path}: the case list holds no cases")
    return cases


def endpoint_arguments(case):
    arguments = []
    if case["inlet"]:
        arguments += ["--inlet", case["inlet"]]
    for outlet in case["outlets"]:
        arguments += ["--outlet", outlet]
    return arguments
