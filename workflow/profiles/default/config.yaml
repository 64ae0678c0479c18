# Local runs: Snakemake uses this profile by default (workflow/profiles/default); explicitly:
#   snakemake --profile workflow/profiles/default
cores: 2
printshellcmds: false
rerun-incomplete: true
keep-going: false
show-failed-logs: true
# job selection by the greedy heuristic: the ILP scheduler costs more CPU than it saves on a DAG of
# about 70 jobs and 2 cores (measured: 10 CPU-s over a full run)
scheduler: greedy
