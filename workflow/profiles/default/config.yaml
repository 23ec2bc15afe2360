# Local run on this machine: snakemake --profile workflow/profiles/default [--configfile ...] [target]
# Jobs get one BLAS/OpenMP/numba thread each (set by the Snakefile), so `cores` jobs fill `cores` cores.
cores: 2
scheduler: greedy          # the ILP scheduler spends minutes on ~300 short jobs; greedy is instant
rerun-incomplete: true     # a job interrupted mid-write is re-run (outputs are written atomically anyway)
printshellcmds: false     # every rule runs a script: the shell command would print "None"
keep-going: false          # stop at the first failing job
show-failed-logs: true
quiet: [host, rules]       # per job: its finished line, progress and time left; per seed: its line. `--quiet host` shows every job's rule block again (README, Console output)
