# Local run on this machine: snakemake [--configfile ...] [target]
# Jobs get one BLAS/OpenMP/numba thread each (set by the Snakefile), so `cores` jobs fill `cores` cores.
cores: all                 # every core of the machine (`-j N` or `--cores N` on the command line to share it)
scheduler: greedy          # the ILP scheduler spends minutes on ~300 short jobs; greedy is instant
# Snakemake 9.27 re-plans once per rate-limit window for every job finished so far (each wake-up
# arms one more timer; snakemake/snakemake#3744), so with the default 100/1s its own process took
# 180 s of CPU in the small pipeline's 460 s on 2 cores.  A 5 s window: 69 s, and 384 s of wall
# time.  (The process would then wait up to 5 s for the last timer before it exits; the Snakefile
# cancels those timers when the workflow ends.)
max-jobs-per-timespan: "500/5s"
rerun-incomplete: true     # a job interrupted mid-write is re-run (outputs are written atomically anyway)
printshellcmds: false     # every rule runs a script: the shell command would print "None"
keep-going: false          # stop at the first failing job
show-failed-logs: true
quiet: [host, rules]       # per job: its finished line, progress and time left; per seed: its line. `--quiet host` shows every job's rule block again (README, Console output)
