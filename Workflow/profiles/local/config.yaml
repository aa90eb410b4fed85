# One machine: snakemake -s Workflow/Snakefile --profile Workflow/profiles/local -j N --config cases=LIST.csv
# Add --resources mem_mb=M to run only as many cases at once as their estimated memory lets fit in M.
cores: all
keep-going: true
rerun-incomplete: true
