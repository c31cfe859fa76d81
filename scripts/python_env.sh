# Sourced by the scripts that run Python: sets ILPO_PYTHON, the one setting that names the
# interpreter (the tests read the same variable, with CMake's ILPO_PYTHON as their default).
# Default: Debian's /usr/bin/python3 when it has h5py (scripts/setup.sh installs h5py, numpy,
# matplotlib and torch for it), else the python3 on PATH.
if [ -z "${ILPO_PYTHON:-}" ]; then
  if /usr/bin/python3 -c 'import h5py' 2>/dev/null; then
    ILPO_PYTHON=/usr/bin/python3
  else
    ILPO_PYTHON=$(command -v python3 || echo python3)
  fi
fi
export ILPO_PYTHON
