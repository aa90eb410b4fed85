"""The cohort workflow (Workflow/Snakefile) run as a user runs it.

    WorkflowRun.py local TOOL WORKFLOW WORK [--no-report]
    WorkflowRun.py slurm TOOL WORKFLOW WORK LOCALWORK [--no-report]

--no-report: the tool was built without rendering (the reports are then off);
they are off too where there is neither a display nor Xvfb.

local: four phantoms and a broken input; snakemake -j 2 is killed (SIGKILL, its
  whole process group) once the first phantom is finished, then resumed. Checks:
  the cases finished before the kill are not redone, the run completes, the
  broken case is listed with exit status 2 and its error, the cohort table has
  every branch of every case, and a case redone gives the same bytes.
slurm: starts munged, slurmctld and slurmd on localhost (a generated
  slurm.conf in WORK, the node as `slurmd -C` finds it), runs the same case
  list through Slurm (--profile Workflow/profiles/slurm), checks that each case
  was a Slurm job asking for the memory derived from its estimate, and that the
  cohort table equals the local run's (LOCALWORK); stops the daemons.
Exit 77 (skipped) with a message when snakemake is missing or Slurm cannot start.
"""
import base64
import csv
import hashlib
import html
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import xml.dom.minidom

SKIP = 77
PHANTOMS = "y,straight,stenosis,torus"
# Tiny meshes keep the test short; the lower memory floor lets the derived
# requests differ from case to case.
CONFIG = ["extract_options=--cells-across 6", "report_size=320x240", "mem_min_mb=64"]
REPORTS = True


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def skip(message):
    print(f"SKIP: {message}")
    sys.exit(SKIP)


def snakemake_command():
    found = shutil.which("snakemake")
    if not found:
        skip("snakemake is not installed (Debian: apt-get install snakemake; Scripts/install-dependencies.sh)")
    return [found]


def make_cases(workflow, tool, folder):
    subprocess.run([sys.executable, os.path.join(workflow, "samples", "make_samples.py"), folder,
                    "--tool", tool, "--phantoms", PHANTOMS], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(folder, "cases.csv")


def workflow_command(workflow, tool, cases, output, profile, extra=()):
    return snakemake_command() + ["-s", os.path.join(workflow, "Snakefile"),
                                  "--profile", os.path.join(workflow, "profiles", profile),
                                  "--config", f"cases={cases}", f"output={output}", f"tool={tool}",
                                  f"report={'yes' if REPORTS else 'no'}"] + CONFIG + list(extra)


def digest(folder):
    """path -> sha256 of every file below folder."""
    result = {}
    for root, _, files in os.walk(folder):
        for name in files:
            path = os.path.join(root, name)
            with open(path, "rb") as stream:
                result[os.path.relpath(path, folder)] = hashlib.sha256(stream.read()).hexdigest()
    return result


def identity(path):
    status = os.stat(path)
    return (status.st_ino, status.st_mtime_ns)


def incomplete_outputs(work):
    """Outputs snakemake's bookkeeping marks as started but not finished."""
    # Snakemake names each record by the base64 of the output's path, split
    # into folders prefixed with "@" when it is longer than a file name may be
    # (deep checkouts); other files there (migration_underway) are not records.
    folder = os.path.join(work, ".snakemake", "incomplete")
    result = set()
    for root, _, names in os.walk(folder):
        prefix = "".join(part[1:] for part in os.path.relpath(root, folder).split(os.sep)
                         if part.startswith("@"))
        for name in names:
            try:
                path = base64.urlsafe_b64decode((prefix + name).encode()).decode()
            except (ValueError, UnicodeDecodeError):
                continue
            result.add(os.path.normpath(path))
    return result


def read_csv(path):
    with open(path, newline="") as stream:
        return list(csv.DictReader(stream))


def check_cohort(out, cases_csv):
    """The cohort outputs against the case list and each case's own files."""
    cohort = os.path.join(out, "cohort")
    cases = read_csv(os.path.join(cohort, "cases.csv"))
    names = [row["case"] for row in cases]
    if names != PHANTOMS.split(",") + ["broken"]:
        fail(f"cases.csv lists {names}")
    for row in cases:
        if row["case"] == "broken":
            if row["status"] != "failed" or row["exit_status"] != "2" or "broken.stl" not in row["error"]:
                fail(f"the broken case is recorded as {row}")
        elif row["status"] != "ok":
            fail(f"case {row['case']} is recorded as {row}")
    branches = read_csv(os.path.join(cohort, "branches.csv"))
    for row in cases:
        own = read_csv(os.path.join(out, "cases", row["case"], "extract", "measurements.csv")) \
            if row["status"] == "ok" else []
        listed = [b for b in branches if b["case"] == row["case"]]
        if len(listed) != len(own) or int(row["branches"]) != len(own):
            fail(f"{row['case']}: {len(listed)} rows in branches.csv, {len(own)} branches measured")
        for mine, theirs in zip(listed, own):
            for column, value in theirs.items():
                if mine[column] != value:
                    fail(f"{row['case']} branch {theirs['branch_id']}: {column} is {mine[column]}, measured {value}")
    if len([b for b in branches if b["case"] == "y"]) != 3:
        fail("the Y phantom should give 3 branches")
    if not any(b["stenosis_percent"] for b in branches if b["case"] == "stenosis"):
        fail("no stenosis value for the stenosis phantom")
    with open(os.path.join(cohort, "branches.tsv")) as stream:
        tsv = [line.rstrip("\n").split("\t") for line in stream]
    with open(os.path.join(cohort, "branches.csv"), newline="") as stream:
        if tsv != list(csv.reader(stream)):
            fail("branches.tsv differs from branches.csv")
    with open(os.path.join(cohort, "branches.schema.tsv")) as stream:
        schema = [line.split("\t")[0] for line in stream][1:]
    if schema != tsv[0]:
        fail("branches.schema.tsv does not describe every column of branches.tsv")
    with open(os.path.join(cohort, "index.html")) as stream:
        page = stream.read()
    for plot in ("length", "tortuosity", "min-radius", "stenosis"):
        if f'src="{plot}.svg"' not in page:
            fail(f"the cohort page shows no {plot}.svg")
        document = xml.dom.minidom.parse(os.path.join(cohort, plot + ".svg"))
        if not document.getElementsByTagName("rect")[1:]:
            fail(f"{plot}.svg has no bars")
    broken = [row for row in cases if row["case"] == "broken"][0]
    if html.escape(broken["error"]) not in page or "<td>2</td>" not in page:
        fail("the cohort page does not list the failed case with its exit status and error")
    for row in cases:
        if not REPORTS:
            continue
        if row["status"] == "ok" and f'cases/{row["case"]}/report/index.html' not in page:
            fail(f"no link to the report of {row['case']}")
        if row["status"] == "ok" and not os.path.exists(os.path.join(out, "cases", row["case"], "report", "centerline.png")):
            fail(f"no report pictures for {row['case']}")


def run_local(tool, workflow, work):
    snakemake_command()
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    cases = make_cases(workflow, tool, os.path.join(work, "cases"))
    out = os.path.join(work, "out")
    command = workflow_command(workflow, tool, cases, out, "local", ["-j", "2"])
    log = open(os.path.join(work, "first-run.log"), "wb")
    # Its own session, so the kill takes snakemake and every job it started.
    first = subprocess.Popen(command, cwd=work, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    names = PHANTOMS.split(",") + ["broken"]
    report = lambda name: os.path.join(out, "cases", name, "report", "status.json")

    def finished_cases():
        # Done by snakemake's own account: the report written and not marked incomplete.
        incomplete = incomplete_outputs(work)
        return [name for name in names if os.path.exists(report(name)) and not
                {os.path.normpath(os.path.join(out, "cases", name, step)) for step in ("extract", "report")} & incomplete]

    # A phantom, not only the broken case (which is done at once), finished first.
    while first.poll() is None and not [name for name in finished_cases() if name != "broken"]:
        time.sleep(0.1)
    if first.poll() is not None:
        fail(f"snakemake ended (status {first.returncode}) before the first case was done; see {log.name}")
    os.killpg(first.pid, signal.SIGKILL)
    first.wait()
    log.close()
    incomplete = incomplete_outputs(work)
    finished = finished_cases()
    if len(finished) == len(names):
        fail("every case was finished when the run was killed: nothing left to resume")
    before = {name: [identity(os.path.join(out, "cases", name, step, "status.json")) for step in ("extract", "report")]
              for name in finished}
    print(f"killed after {', '.join(finished)}; started but unfinished: {len(incomplete)} outputs")

    # The lock of the killed run is released, then the run resumes.
    subprocess.run(command + ["--unlock"], cwd=work, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(work, "resume.log"), "wb") as resume_log:
        status = subprocess.run(command, cwd=work, stdout=resume_log, stderr=subprocess.STDOUT).returncode
    if status != 0:
        fail(f"the resumed run exited {status}; see {work}/resume.log")
    for name in finished:
        after = [identity(os.path.join(out, "cases", name, step, "status.json")) for step in ("extract", "report")]
        if after != before[name]:
            fail(f"case {name} was finished before the kill but was done again")
    check_cohort(out, cases)

    # A case done again gives the same bytes (its folders and the cohort's).
    redo = [name for name in PHANTOMS.split(",") if name not in finished][0]
    folders = [os.path.join(out, "cases", redo, "extract"), os.path.join(out, "cases", redo, "report"),
               os.path.join(out, "cohort")]
    first_digest = [digest(folder) for folder in folders]
    done_first = identity(os.path.join(out, "cases", redo, "extract", "status.json"))
    with open(os.path.join(work, "redo.log"), "wb") as redo_log:
        status = subprocess.run(command + ["--forcerun", os.path.join(out, "cases", redo, "extract")], cwd=work,
                                stdout=redo_log, stderr=subprocess.STDOUT).returncode
    if status != 0:
        fail(f"the run redoing {redo} exited {status}")
    if identity(os.path.join(out, "cases", redo, "extract", "status.json")) == done_first:
        fail(f"--forcerun did not redo {redo}")
    for folder, expected in zip(folders, first_digest):
        got = digest(folder)
        if got != expected:
            changed = sorted(k for k in set(got) | set(expected) if got.get(k) != expected.get(k))
            fail(f"{redo} done again: {folder} differs in {changed}")
    print(f"resumed; cohort table checked; {redo} done again gives the same bytes")
    return 0


class SlurmCluster:
    """munged + slurmctld + slurmd on localhost, in a folder of their own."""

    def __init__(self, folder):
        self.folder = folder
        self.processes = []
        self.environment = dict(os.environ)

    def free_port(self):
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            return probe.getsockname()[1]

    def log_tails(self):
        text = ""
        for name in ("munged.log", "slurmctld.log", "slurmd.log"):
            path = os.path.join(self.folder, name)
            if os.path.exists(path):
                with open(path, errors="replace") as stream:
                    text += f"--- {name}\n" + "".join(stream.readlines()[-8:])
        return text

    def start(self):
        for program in ("munged", "slurmctld", "slurmd", "sbatch", "srun", "scontrol", "sinfo"):
            if not shutil.which(program) and not os.path.exists(f"/usr/sbin/{program}"):
                skip(f"Slurm cannot start: {program} is not installed (Debian: apt-get install slurm-wlm munge)")
        sbin = lambda name: shutil.which(name) or f"/usr/sbin/{name}"
        f = self.folder
        os.makedirs(os.path.join(f, "state"))
        os.makedirs(os.path.join(f, "spool"))
        with open(os.path.join(f, "munge.key"), "wb") as key:
            key.write(os.urandom(1024))
        os.chmod(os.path.join(f, "munge.key"), 0o400)
        socket_path = os.path.join(f, "munge.socket")
        munged = [sbin("munged"), "--foreground", "--force", f"--socket={socket_path}",
                  f"--key-file={f}/munge.key", f"--pid-file={f}/munged.pid", f"--log-file={f}/munged.log",
                  f"--seed-file={f}/munged.seed"]
        self.processes.append(subprocess.Popen(munged, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT))
        node = subprocess.run([sbin("slurmd"), "-C"], capture_output=True, text=True).stdout.splitlines()
        node = [line for line in node if line.startswith("NodeName=")]
        if not node:
            skip("Slurm cannot start: slurmd -C does not describe this machine")
        hostname = node[0].split()[0].split("=", 1)[1]
        user = os.environ.get("USER") or __import__("pwd").getpwuid(os.getuid()).pw_name
        self.environment.update(SLURM_CONF=os.path.join(f, "slurm.conf"), USER=user)
        with open(os.path.join(f, "slurm.conf"), "w") as conf:
            conf.write(f"""ClusterName=fctest
SlurmctldHost={hostname}(127.0.0.1)
SlurmctldPort={self.free_port()}
SlurmdPort={self.free_port()}
SlurmUser={user}
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={socket_path}
StateSaveLocation={f}/state
SlurmdSpoolDir={f}/spool
SlurmctldPidFile={f}/slurmctld.pid
SlurmdPidFile={f}/slurmd.pid
SlurmctldLogFile={f}/slurmctld.log
SlurmdLogFile={f}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
ReturnToService=2
MinJobAge=3600
{node[0]} NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes={hostname} Default=YES MaxTime=INFINITE State=UP
""")
        for daemon in ("slurmctld", "slurmd"):
            self.processes.append(subprocess.Popen([sbin(daemon), "-D", "-f", os.path.join(f, "slurm.conf")],
                                                   env=self.environment, stdout=subprocess.DEVNULL,
                                                   stderr=subprocess.STDOUT))
        deadline = time.monotonic() + 60
        state = ""
        while time.monotonic() < deadline:
            for process in self.processes:
                if process.poll() is not None:
                    self.stop()
                    skip(f"Slurm cannot start: {process.args[0]} exited {process.returncode}\n{self.log_tails()}")
            result = subprocess.run(["sinfo", "-h", "-o", "%T"], env=self.environment, capture_output=True, text=True)
            state = result.stdout.strip()
            if state == "idle":
                return
            time.sleep(0.5)
        self.stop()
        skip(f"Slurm cannot start: the node is '{state}' after 60 s\n{self.log_tails()}")

    def jobs(self):
        """name, memory (MB) of every job the controller knows."""
        text = subprocess.run(["scontrol", "show", "job", "-o"], env=self.environment, capture_output=True,
                              text=True).stdout
        jobs = []
        for line in text.splitlines():
            fields = dict(item.split("=", 1) for item in line.split() if "=" in item)
            jobs.append((fields.get("JobName", ""), fields.get("MinMemoryNode", ""), fields.get("JobState", ""),
                         fields.get("TimeLimit", "")))
        return jobs

    def stop(self):
        for process in reversed(self.processes):
            if process.poll() is None:
                process.terminate()
        for process in reversed(self.processes):
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        self.processes = []


def run_slurm(tool, workflow, work, local_work):
    snakemake_command()
    local_cases = os.path.join(local_work, "cases", "cases.csv")
    local_cohort = os.path.join(local_work, "out", "cohort")
    if not os.path.exists(os.path.join(local_cohort, "branches.csv")):
        fail(f"no local run to compare with in {local_work} (CommandLine.workflow runs first)")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # Sockets have short path limits: the daemons live in a short temporary folder.
    cluster = SlurmCluster(tempfile.mkdtemp(prefix="fc-slurm-"))
    try:
        cluster.start()
        out = os.path.join(work, "out")
        # The same case files as the local run, so the tables can be compared byte for byte.
        command = workflow_command(workflow, tool, local_cases, out, "slurm", ["-j", "4"])
        with open(os.path.join(work, "slurm-run.log"), "wb") as log:
            status = subprocess.run(command, cwd=work, env=cluster.environment, stdout=log,
                                    stderr=subprocess.STDOUT).returncode
        if status != 0:
            fail(f"the workflow through Slurm exited {status}; see {work}/slurm-run.log\n{cluster.log_tails()}")
        jobs = cluster.jobs()
        names = PHANTOMS.split(",") + ["broken"]
        extract_jobs = [job for job in jobs if job[0].startswith("snakejob_extract")]
        report_jobs = [job for job in jobs if job[0].startswith("snakejob_report")]
        if len(extract_jobs) != len(names) or len(report_jobs) != len(names):
            fail(f"Slurm ran {len(extract_jobs)} extract and {len(report_jobs)} report jobs, expected {len(names)} each: {jobs}")
        if any(job[2] != "COMPLETED" for job in extract_jobs + report_jobs):
            fail(f"not every Slurm job completed: {jobs}")
        # Each extract job asked for what its estimate gives: memory 1.5 x the
        # estimate (floor 64 MB here), time 10 min + 10 min per 100k tetrahedra.
        expected = []
        for name in names:
            with open(os.path.join(out, "cases", name, "estimate.json")) as stream:
                estimate = json.load(stream)
            minutes = math.ceil(10 + 10 * estimate.get("tetrahedra", 0) / 1e5)
            expected.append((f"{max(64, math.ceil(1.5 * estimate.get('memory_bytes', 0) / 2**20))}M",
                             f"{minutes // 60:02d}:{minutes % 60:02d}:00"))
        asked = [(job[1], job[3]) for job in extract_jobs]
        if sorted(asked) != sorted(expected):
            fail(f"the extract jobs asked for (memory, time) {sorted(asked)}, the estimates give {sorted(expected)}")
        for table in ("branches.csv", "branches.tsv", "cases.csv"):
            with open(os.path.join(out, "cohort", table), "rb") as mine, open(os.path.join(local_cohort, table), "rb") as theirs:
                if mine.read() != theirs.read():
                    fail(f"{table} through Slurm differs from the local run's")
        print(f"{len(extract_jobs) + len(report_jobs)} Slurm jobs (memory {sorted(asked)}); "
              "the cohort table equals the local run's")
    finally:
        cluster.stop()
        shutil.rmtree(cluster.folder, ignore_errors=True)
    return 0


if __name__ == "__main__":
    if "--no-report" in sys.argv:
        sys.argv.remove("--no-report")
        REPORTS = False
    elif not os.environ.get("DISPLAY") and not shutil.which("Xvfb"):
        print("note: no display and no Xvfb: the workflow runs without the per-case reports")
        REPORTS = False
    if len(sys.argv) < 5 or sys.argv[1] not in ("local", "slurm") or (sys.argv[1] == "slurm" and len(sys.argv) < 6):
        print(__doc__, file=sys.stderr)
        sys.exit(1)
    tool, workflow, work = (os.path.abspath(path) for path in sys.argv[2:5])
    if sys.argv[1] == "local":
        sys.exit(run_local(tool, workflow, work))
    sys.exit(run_slurm(tool, workflow, work, os.path.abspath(sys.argv[5])))
