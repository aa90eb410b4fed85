# Defaults of the cohort workflow; override with --config KEY=VALUE or a
# config file of your own (--configfile). See README.md, "Cohorts".

# The case list, as `flowcenterline batch` takes it (CSV: case, input, inlet,
# outlets, options). Required: --config cases=LIST.csv
cases: ""
# Everything goes below this folder (relative to where snakemake runs).
output: "cohort"
# The flowcenterline executable (a path, or a name found on PATH).
tool: "flowcenterline"
# Extract options added to every case before its own options (a case's own
# options win), e.g. "--cells-across 6".
extract_options: ""
# Per-case report (pictures + HTML). It renders through X: "auto" runs it under
# an Xvfb of its own when there is no DISPLAY; "yes"/"no" force it.
report: true
xvfb: "auto"
report_size: "640x480"

# Resources per case, from `flowcenterline extract --estimate-memory`:
#   mem_mb  = max(mem_min_mb, mem_factor x estimated peak), capped at mem_max_mb
#   runtime = runtime_base_minutes + runtime_minutes_per_100k_tetrahedra x tetrahedra / 1e5
# both times the attempt number (--restart-times retries with more). The case
# is stopped (recorded as a timeout) at 90 % of its runtime, before a
# scheduler's own limit ends the job.
mem_factor: 1.5
mem_min_mb: 512
mem_max_mb: 65536
runtime_base_minutes: 10
runtime_minutes_per_100k_tetrahedra: 10
report_mem_mb: 1024
report_runtime_minutes: 10
