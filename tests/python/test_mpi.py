#!/usr/bin/python3
"""rfbcoating.mpi: the launcher from RFB_MPIEXEC, the command for n ranks (argv itself for one;
Open MPI's flags only for Open MPI's launcher), the rank counts a log states and the check on
them."""
import os
import tempfile
import unittest
from unittest import mock

from rfbcoating import mpi

LOG = """nProcs : 2
nProcsSimpleSum : 0
  1 by 2 by 1 MPI processor grid
MPI_Comm_size = 2
"""


def fake_launcher(folder, version):
    path = os.path.join(folder, "launcher")
    with open(path, "w") as f:
        f.write(f"#!/bin/sh\necho '{version}'\n")
    os.chmod(path, 0o755)
    return path


class Launcher(unittest.TestCase):
    def test_launcher_from_the_environment(self):
        with mock.patch.dict(os.environ, {"RFB_MPIEXEC": "/opt/mpi/bin/mpiexec"}):
            self.assertEqual(mpi.launcher(), "/opt/mpi/bin/mpiexec")
        with mock.patch.dict(os.environ):
            os.environ.pop("RFB_MPIEXEC", None)
            self.assertEqual(mpi.launcher(), "mpirun")

    def test_one_rank_is_started_directly(self):
        self.assertEqual(mpi.command(("solver", "-case", "c"), 1), ["solver", "-case", "c"])

    def test_other_launchers_get_no_open_mpi_flags(self):
        with tempfile.TemporaryDirectory() as tmp:
            program = fake_launcher(tmp, "HYDRA build details: MPICH")
            with mock.patch.dict(os.environ, {"RFB_MPIEXEC": program}):
                self.assertEqual(mpi.command(["solver"], 64 * (os.cpu_count() or 1)),
                                 [program, "-n", str(64 * (os.cpu_count() or 1)), "solver"])

    def test_open_mpi_flags(self):
        with tempfile.TemporaryDirectory() as tmp:
            program = fake_launcher(tmp, "mpirun (Open MPI) 4.1.4")
            n = (os.cpu_count() or 1) + 1
            with mock.patch.dict(os.environ, {"RFB_MPIEXEC": program}):
                got = mpi.command(["solver"], n)
            self.assertEqual(got[:3], [program, "-n", str(n)])
            self.assertEqual(got[-1], "solver")
            self.assertIn("--oversubscribe", got)
            self.assertEqual("--allow-run-as-root" in got, os.geteuid() == 0)


class Ranks(unittest.TestCase):
    def test_every_count_in_order(self):
        self.assertEqual(mpi.ranks_reported(LOG), [2, 2, 2])
        self.assertEqual(mpi.ranks_reported("  2 by 1 by 2 MPI processor grid\nnProcs : 3\n"), [4, 3])

    def test_assert_ranks(self):
        mpi.assert_ranks(LOG, 2, "log")
        with self.assertRaises(SystemExit):
            mpi.assert_ranks(LOG, 1, "log")
        with self.assertRaises(SystemExit):
            mpi.assert_ranks("no counts here", 1, "log")


if __name__ == "__main__":
    unittest.main()
