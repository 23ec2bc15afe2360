#!/usr/bin/env bash
# Create .venv (if missing) and install the project with every dependency pinned by requirements.lock.
# Extras: `test`, or those EXTRAS names (comma-separated: EXTRAS=test,slurm).  A stamp in .venv
# records what was installed from which pyproject.toml and requirements.lock; when it already
# covers the request, pip does not run, so a second call is instant and never rewrites the
# environment under a process that is using it (.ci/run runs the SLURM check beside the tests).
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PYTHON" -m venv .venv
fi
stamp=.venv/arhc-installed
sources=$(cat pyproject.toml requirements.lock | sha256sum | cut -d' ' -f1)
IFS=, read -ra extras <<<"${EXTRAS:-test}"
installed=()   # extras installed from these sources, by the stamp
{ read -r stamped && [ "$stamped" = "$sources" ] && mapfile -t installed; } 2>/dev/null <"$stamp" || true
covered() {
  local extra
  for extra in "${extras[@]}"; do
    printf '%s\n' "${installed[@]}" | grep -qx "$extra" || return 1
  done
}
if ! covered; then
  extras+=("${installed[@]}")   # keep what is there
  rm -f "$stamp"
  .venv/bin/python -m pip install --quiet --disable-pip-version-check -c requirements.lock \
    -e ".[$(IFS=,; echo "${extras[*]}")]"
  { echo "$sources"; printf '%s\n' "${extras[@]}" | sort -u; } >"$stamp"
fi
# Byte-code of the package, written once: an environment with PYTHONDONTWRITEBYTECODE (this
# machine's) never writes it on import, and every job would compile the sources again.
.venv/bin/python -m compileall -q arhc >/dev/null
# Compile the numba kernels once (numba caches them beside the sources), so that the first jobs
# of a run do not each compile them (~70 s of one core); ~1.5 s once they are cached.  The
# planners' kernels and the closed loop's (SLAM, 20 Hz loop) compile in two processes at once.
warm_up() { .venv/bin/python -c "from arhc import numerics; numerics.apply(); $1"; }
warm_up "from arhc.sim import planner, standoff_tracking; planner.warm_up(); standoff_tracking.warm_up()" &
planners=$!
warm_up "from arhc.sim import simulation; simulation.warm_up()"
wait "$planners"
