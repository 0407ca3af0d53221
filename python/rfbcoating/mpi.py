"""The build's MPI launcher for the test tools, and the check that a run used the ranks it asked for.

ctest gives every test RFB_MPIEXEC = CMake's MPIEXEC_EXECUTABLE (the loops at the end of
tests/CMakeLists.txt and openfoam-solver/CMakeLists.txt); outside ctest the launcher is
"mpirun" on PATH. The case drivers do the same in bash (cases/common/driver_lib.sh).

API (`from rfbcoating import mpi`; used by tests/tools and cases/fb-paper/smoke_test.py):
  launcher() -> str
      $RFB_MPIEXEC, else "mpirun".
  command(argv, n) -> list
      argv started on n ranks: [launcher, "-n", n, <Open MPI flags>] + argv for n > 1; argv itself
      for n == 1 (a serial run is started directly, as a user starts it). The Open MPI flags,
      only when the launcher is Open MPI's (docs/dependencies.md#runtime-quirks):
      --allow-run-as-root when run as root, --oversubscribe when n exceeds the machine's CPUs.
  ranks_reported(text) -> list of int
      every rank count a log states, in order: OpenFOAM's header line "nProcs : N", LIGGGHTS'
      "A by B by C MPI processor grid" (A B C), the gtest main's "MPI_Comm_size = N"
      (tests/integration/mpi_gtest_main.cpp).
  assert_ranks(text, n, what) -> None
      exits the tool (status 1) unless text states a rank count and every count it states is n;
      what names the run in the message (e.g. the log's path).
"""
import functools
import os
import re
import subprocess
import sys

_NPROCS = re.compile(r"^nProcs\s*:\s*(\d+)\s*$", re.MULTILINE)  # OpenFOAM header; not "nProcsSimpleSum"
_GRID = re.compile(r"^\s*(\d+) by (\d+) by (\d+) MPI processor grid", re.MULTILINE)  # LIGGGHTS / LAMMPS
_GTEST = re.compile(r"^MPI_Comm_size = (\d+)", re.MULTILINE)  # tests/integration/mpi_gtest_main.cpp


def launcher():
    """The MPI launcher: $RFB_MPIEXEC (set by ctest to the build's), else mpirun."""
    return os.environ.get("RFB_MPIEXEC", "mpirun")


@functools.lru_cache(maxsize=None)
def _is_open_mpi(program):
    try:
        out = subprocess.run([program, "--version"], capture_output=True, text=True, errors="replace", timeout=60)
    except (OSError, subprocess.TimeoutExpired) as e:
        sys.exit(f"MPI launcher '{program}' does not run ({e}): install openmpi-bin or set RFB_MPIEXEC")
    return "Open MPI" in out.stdout + out.stderr or "OpenRTE" in out.stdout + out.stderr


def command(argv, n):
    """argv started on n ranks by the launcher (argv itself when n == 1)."""
    argv = list(argv)
    if n == 1:
        return argv
    program = launcher()
    flags = []
    if _is_open_mpi(program):
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            flags.append("--allow-run-as-root")
        if n > (os.cpu_count() or 1):
            flags.append("--oversubscribe")
    return [program, "-n", str(n)] + flags + argv


def ranks_reported(text):
    """Every rank count the log text states (OpenFOAM, LIGGGHTS, our gtest main), in order."""
    found = [(m.start(), int(m.group(1))) for m in _NPROCS.finditer(text)]
    found += [(m.start(), int(m.group(1)) * int(m.group(2)) * int(m.group(3))) for m in _GRID.finditer(text)]
    found += [(m.start(), int(m.group(1))) for m in _GTEST.finditer(text)]
    return [n for _, n in sorted(found)]


def assert_ranks(text, n, what):
    """Exit the tool unless the log text of the run `what` states n ranks, and only n."""
    counts = ranks_reported(text)
    if not counts:
        sys.exit(f"{what}: the log states no rank count (no 'nProcs : N', 'A by B by C MPI processor grid' "
                 f"or 'MPI_Comm_size = N'): cannot tell whether the run used {n} ranks")
    wrong = sorted(set(c for c in counts if c != n))
    if wrong:
        sys.exit(f"{what}: asked for {n} MPI ranks, the run used {', '.join(map(str, wrong))}")
