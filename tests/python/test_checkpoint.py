#!/usr/bin/python3
"""rfbcoating.checkpoint on a hand-built run folder: `latest` reads the record and names what is
missing; `prepare` removes the time folders after the checkpoint (also in processor*/), the
tracked dump's samples after its step and a snapshot cut short, the per-step dumps after it and
the end-of-run files, keeps the logs as *.until-<T>, and leaves everything up to the checkpoint."""
import os
import tempfile
import unittest

from rfbcoating import checkpoint


def snapshot(step, ids, cut=False):
    rows = "".join("%d 0.%d\n" % (i, i) for i in ids)
    text = ("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
            "ITEM: ATOMS id f_spray[1]\n%s" % (step, len(ids), rows))
    return text[:-6] if cut else text


def touch(path, text=""):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


class Checkpoint(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.run = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def record(self, name="0.1", step=1000):
        touch(os.path.join(self.run, "checkpoints", "latest"), "time %s\nstep %d\nrestart x\n" % (name, step))
        touch(os.path.join(self.run, "checkpoints", "dem_%s.restart" % name), "r")

    def test_latest_names_what_is_missing(self):
        with self.assertRaisesRegex(checkpoint.CheckpointError, "no complete checkpoint"):
            checkpoint.latest(self.run)
        touch(os.path.join(self.run, "checkpoints", "latest"), "time 0.1\nstep 1000\n")
        with self.assertRaisesRegex(checkpoint.CheckpointError, r"dem_0\.1\.restart is missing"):
            checkpoint.latest(self.run)
        touch(os.path.join(self.run, "checkpoints", "latest"), "time 0.1\n")
        with self.assertRaisesRegex(checkpoint.CheckpointError, "expected lines"):
            checkpoint.latest(self.run)
        self.record()
        self.assertEqual(checkpoint.latest(self.run), ("0.1", 0.1, 1000))

    def test_prepare_takes_the_run_back_to_the_checkpoint(self):
        self.record("0.1", 1000)
        for case in ("", "processor0", "processor1"):
            for t in ("0", "0.05", "0.1", "0.15", "0.2"):
                touch(os.path.join(self.run, case, t, "U"))
        dumps = os.path.join(self.run, "VTK-particles")
        touch(os.path.join(dumps, "tracked.txt"),
              snapshot(900, [1, 2]) + snapshot(1000, [1, 2]) + snapshot(1100, [1, 2]) + snapshot(1200, [1, 2], cut=True))
        for step in (0, 1000, 2000):
            for ext in ("txt", "vtk"):
                touch(os.path.join(dumps, "particles_%d.%s" % (step, ext)))
        for f in ("summary.txt", "bed.png", "results/manifest.json", "VTK/x.vtk", "VTK-particles/particles_final.txt",
                  "postProcessing/bed_final.restart", "log.cfdDemFoam", "log.liggghts"):
            touch(os.path.join(self.run, f), "x")
        touch(os.path.join(self.run, "postProcessing", "pressureDrop.dat"), "kept: the solver trims it")
        name, step, removed = checkpoint.prepare(self.run)
        self.assertEqual((name, step), ("0.1", 1000))
        for case in ("", "processor0", "processor1"):
            left = sorted(d for d in os.listdir(os.path.join(self.run, case)) if d[0].isdigit())
            self.assertEqual(left, ["0", "0.05", "0.1"], case)
        with open(os.path.join(dumps, "tracked.txt")) as f:
            self.assertEqual(f.read(), snapshot(900, [1, 2]) + snapshot(1000, [1, 2]))
        self.assertEqual(sorted(os.listdir(dumps)), ["particles_0.txt", "particles_0.vtk", "particles_1000.txt",
                                                     "particles_1000.vtk", "tracked.txt"])
        for gone in ("summary.txt", "bed.png", "results", "VTK", "postProcessing/bed_final.restart", "log.cfdDemFoam"):
            self.assertFalse(os.path.exists(os.path.join(self.run, gone)), gone)
        for kept in ("log.cfdDemFoam.until-0.1", "log.liggghts.until-0.1", "postProcessing/pressureDrop.dat"):
            self.assertTrue(os.path.exists(os.path.join(self.run, kept)), kept)
        self.assertIn("2 samples of VTK-particles/tracked.txt", removed)
        # a second prepare finds nothing more to remove after the checkpoint
        self.assertEqual(checkpoint.prepare(self.run)[2], [])

    def test_a_file_that_is_not_a_dump_is_named(self):
        path = os.path.join(self.run, "tracked.txt")
        touch(path, "step,time\n1,2\n")
        with self.assertRaisesRegex(checkpoint.CheckpointError, "tracked.txt: not a LIGGGHTS text dump"):
            checkpoint.trim_dump(path, 10)

    def test_command_line_exit_status(self):
        self.assertEqual(checkpoint.main(["checkpoint", "latest", self.run]), 1)
        self.record()
        self.assertEqual(checkpoint.main(["checkpoint", "latest", self.run]), 0)
        self.assertEqual(checkpoint.main(["checkpoint", "bogus", self.run]), 2)


if __name__ == "__main__":
    unittest.main()
