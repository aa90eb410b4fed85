# Slurm through Snakemake 7's own executor (--slurm): every extract and report
# is a job of its own, asking for the memory (mem_mb) and time (runtime,
# minutes) derived from `flowcenterline extract --estimate-memory`; the
# estimate and the cohort step run where snakemake runs. A job that Slurm
# kills (memory, time) is retried once with twice the request.
# Add --default-resources slurm_account=ACCOUNT slurm_partition=PARTITION where
# the cluster needs them (else the default partition is taken).
slurm: true
jobs: 100
keep-going: true
rerun-incomplete: true
restart-times: 1
latency-wait: 60
max-status-checks-per-second: 1
