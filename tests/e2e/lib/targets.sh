# tests/e2e/lib/targets.sh - sourced after lib/common.sh by the tests of the MATLAB/Octave and
# Python programs (language.md 10.6): py, the Python they run (/usr/bin/python3, which has
# Debian's numpy and scipy; another python3 may come first on PATH), and a skip (exit 77)
# when octave or those modules are missing (make deps installs them).
py=/usr/bin/python3
command -v octave >/dev/null 2>&1 || { echo "octave is not installed (make deps)"; exit 77; }
$py -c "import numpy, scipy" 2>/dev/null || { echo "python3-numpy and python3-scipy are not installed (make deps)"; exit 77; }
