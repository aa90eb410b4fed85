"""One step of one case, run so that the case's failure is recorded, not raised.

    run_case.py estimate --tool T --output FILE.json --log LOG -- INPUT [extract arguments]
    run_case.py extract  --tool T --output DIR --log LOG --mem-mb M --runtime MIN -- INPUT [extract arguments]
    run_case.py report   --tool T --output DIR --log LOG --runtime MIN [--xvfb auto|yes|no] [--size WxH] --enabled yes|no -- EXTRACTDIR

Each writes its result (estimate.json, or DIR/status.json beside what the tool
wrote) and exits 0 whatever the tool did: exit status and error go into the
status file for the cohort page. The file holds no times or paths of this run,
so a case that is redone gives the same bytes. Only an interruption (SIGINT,
SIGTERM: the workflow itself was stopped) exits non-zero, so the scheduler
treats the job as unfinished and the next run redoes it.
"""
import argparse
import fcntl
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile

INTERRUPTED = 4  # flowcenterline's exit status when stopped by a signal


class Interrupted(Exception):
    pass


def on_signal(number, frame):
    raise Interrupted()


def last_error(log_text):
    """The last "flowcenterline: ..." line: the tool's own message."""
    error = ""
    for line in log_text.splitlines():
        if line.startswith("flowcenterline: "):
            error = line[len("flowcenterline: "):]
    return error


def run(command, log_path, timeout_seconds=None):
    """(status, exit status, error) of one tool run; its output appended to the log."""
    with open(log_path, "ab") as log:
        log.write(("$ " + " ".join(command) + "\n").encode())
        log.flush()
        try:
            process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        except OSError as error:
            return "failed", 127, f"cannot run {command[0]}: {error.strerror}", b""
        try:
            output, _ = process.communicate(timeout=timeout_seconds)
        except subprocess.TimeoutExpired:
            process.kill()
            output, _ = process.communicate()
            log.write(output)
            minutes = timeout_seconds / 60
            return "timeout", 128 + signal.SIGKILL, f"stopped after {minutes:.0f} min (90 % of the job's runtime)", output
        except Interrupted:
            process.send_signal(signal.SIGTERM)
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                process.kill()
            raise
        log.write(output)
    code = process.returncode
    text = output.decode(errors="replace")
    if code == INTERRUPTED:
        raise Interrupted()
    if code == 0:
        return "ok", 0, "", output
    if code < 0:
        name = signal.Signals(-code).name if -code in signal.Signals._value2member_map_ else str(-code)
        return "crashed", 128 - code, f"ended by signal {name}" + (": " + last_error(text) if last_error(text) else ""), output
    return "failed", code, last_error(text) or f"exit status {code} (see the log)", output


class VirtualDisplay:
    """An Xvfb of this report's own, on a free display Xvfb picks itself (-displayfd).

    -noreset: an X server resets when its last client leaves, and the report
    opens a window per picture: one opened during the reset fails to connect
    (it did, one report in a few, with `xvfb-run -a`). Servers start one at a
    time on this machine (a lock file), so that no two pick the same display."""

    def __init__(self, log_path):
        self.log_path = log_path
        self.process = None

    def __enter__(self):
        with open(os.path.join(tempfile.gettempdir(), ".flowcenterline-xvfb-start.lock"), "a") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            read_end, write_end = os.pipe()
            with open(self.log_path, "ab") as log:
                self.process = subprocess.Popen(
                    ["Xvfb", "-displayfd", str(write_end), "-noreset", "-nolisten", "tcp", "-screen", "0", "1280x1024x24"],
                    pass_fds=[write_end], stdin=subprocess.DEVNULL, stdout=log, stderr=log)
            os.close(write_end)
            with os.fdopen(read_end, "rb") as stream:
                number = stream.readline().strip()  # written once the server listens; empty if it died
        if not number:
            self.process.wait()
            raise OSError(f"Xvfb did not start (exit status {self.process.returncode})")
        return ":" + number.decode()

    def __exit__(self, *exception):
        self.process.terminate()
        try:
            self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()


def write_json(document, path):
    temporary = path + ".partial"
    with open(temporary, "w") as stream:
        json.dump(document, stream, indent=1, sort_keys=True)
        stream.write("\n")
    os.replace(temporary, path)


def estimate(arguments, extract_arguments):
    command = [arguments.tool, "extract"] + extract_arguments + ["--estimate-memory", "--quiet"]
    status, code, error, output = run(command, arguments.log)
    document = {"status": status, "exit_status": code, "error": error}
    if status == "ok":
        try:
            printed = json.loads(output.decode().strip().splitlines()[-1])
            # Not the limit: it is the machine's, and the file is the case's.
            document.update({key: printed[key] for key in ("lumen_volume_mm3", "tetrahedra", "memory_bytes")})
        except (ValueError, IndexError, KeyError):
            document.update(status="failed", error="the estimate printed no JSON line")
    write_json(document, arguments.output)


def extract(arguments, extract_arguments):
    output = arguments.output.rstrip("/")
    # What a killed run may have left: the folder and extract's temporary siblings.
    parent, name = os.path.split(output)
    for entry in os.listdir(parent or "."):
        if entry == name or entry.startswith(name + "."):
            shutil.rmtree(os.path.join(parent, entry), ignore_errors=True)
    # The memory guard checks the run against what the job was given.
    command = [arguments.tool, "extract", extract_arguments[0], "--max-memory", f"{arguments.mem_mb}M"] + \
        extract_arguments[1:] + ["-o", output]
    status, code, error, _ = run(command, arguments.log, 0.9 * 60 * arguments.runtime)
    os.makedirs(output, exist_ok=True)
    write_json({"stage": "extract", "status": status, "exit_status": code, "error": error},
               os.path.join(output, "status.json"))


def report(arguments, extract_arguments):
    folder = extract_arguments[0]
    output = arguments.output.rstrip("/")
    shutil.rmtree(output, ignore_errors=True)
    with open(os.path.join(folder, "status.json")) as stream:
        extracted = json.load(stream)
    if arguments.enabled != "yes":
        document = {"stage": "report", "status": "skipped", "exit_status": 0, "error": "reports are off (config report)"}
    elif extracted["status"] != "ok":
        document = {"stage": "report", "status": "skipped", "exit_status": 0, "error": "extract failed"}
    else:
        command = [arguments.tool, "report", folder, "-o", output, "--size", arguments.size]
        timeout = 0.9 * 60 * arguments.runtime
        # The report renders through X: without a display, on an Xvfb of its own.
        if arguments.xvfb == "yes" or (arguments.xvfb == "auto" and not os.environ.get("DISPLAY")):
            try:
                with VirtualDisplay(arguments.log) as display:
                    os.environ["DISPLAY"] = display
                    status, code, error, _ = run(command, arguments.log, timeout)
            except OSError as problem:
                status, code, error = "failed", 127, f"no virtual display for the report: {problem}"
        else:
            status, code, error, _ = run(command, arguments.log, timeout)
        document = {"stage": "report", "status": status, "exit_status": code, "error": error}
    os.makedirs(output, exist_ok=True)
    write_json(document, os.path.join(output, "status.json"))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("step", choices=["estimate", "extract", "report"])
    parser.add_argument("--tool", required=True)
    parser.add_argument("--output", required=True)
    parser.add_argument("--log", required=True)
    parser.add_argument("--mem-mb", type=int, default=0)
    parser.add_argument("--runtime", type=float, default=60, help="the job's runtime, minutes")
    parser.add_argument("--enabled", default="yes")
    parser.add_argument("--xvfb", choices=["auto", "yes", "no"], default="auto")
    parser.add_argument("--size", default="640x480")
    if "--" not in sys.argv:
        parser.error("give the tool's arguments after --")
    split = sys.argv.index("--")
    arguments = parser.parse_args(sys.argv[1:split])
    rest = sys.argv[split + 1:]
    if not rest:
        parser.error("nothing after --")
    # A tool on PATH is found here, so the log and errors name what ran.
    arguments.tool = shutil.which(arguments.tool) or arguments.tool
    os.makedirs(os.path.dirname(os.path.abspath(arguments.log)), exist_ok=True)
    open(arguments.log, "wb").close()
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    try:
        {"estimate": estimate, "extract": extract, "report": report}[arguments.step](arguments, rest)
    except Interrupted:
        print(f"run_case.py: {arguments.step} interrupted; the job is left unfinished", file=sys.stderr)
        return INTERRUPTED
    return 0


if __name__ == "__main__":
    sys.exit(main())
