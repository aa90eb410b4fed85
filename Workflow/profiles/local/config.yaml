# One machine: snakemake -s Workflow/Snakefile --profile Workflow/profiles/local -j N --config cases=LIST.csv
cores: all
keep-going: true
rerun-incomplete: true
