#!/usr/bin/python3
"""The ParaView state of a run (cases/common/paraview/bed_state.py) loads a coupled run's VTK
outputs and renders the view of Figs. 6/7 headless: pvbatch under xvfb-run on the quick 10 G run
of validation/paper (made by fig06_07_12_pictures.py --quick when missing) must exit 0 and write a PNG that shows something (not one
colour). Skipped (exit 77) when ParaView is not installed: apt-get install paraview python3-paraview xvfb.

  tests/tools/paraview_state.py [--out PNG]"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
RUN = os.path.join(ROOT, "validation", "run", "paper-quick", "rfb-G10-1.8umf")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", help="keep the picture here")
    a = p.parse_args()
    if not shutil.which("pvbatch") or not shutil.which("xvfb-run"):
        print("skipped: pvbatch or xvfb-run missing (apt-get install paraview python3-paraview xvfb)")
        sys.exit(77)
    if not os.path.exists(os.path.join(RUN, "summary.txt")):  # the quick run of Figs. 6/7/12, made when missing
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "validation", "paper", "fig06_07_12_pictures.py"), "--quick"],
                       check=True)
    run = RUN
    with tempfile.TemporaryDirectory() as work:
        png = a.out or os.path.join(work, "state.png")
        r = subprocess.run(["xvfb-run", "-a", "pvbatch", os.path.join(ROOT, "cases", "common", "paraview", "bed_state.py"),
                            run, png], capture_output=True, text=True, timeout=600)
        if r.returncode != 0 or not os.path.isfile(png):
            sys.exit(f"pvbatch bed_state.py failed ({r.returncode}): {(r.stdout + r.stderr)[-1500:]}")
        import matplotlib.image
        image = matplotlib.image.imread(png)
        spread = float(image[..., :3].std())
        print(f"{png}: {image.shape[1]} x {image.shape[0]} pixels, colour spread {spread:.3f}")
        if spread < 0.02:
            sys.exit("the picture is (nearly) one colour: nothing was drawn")
    print("OK")


if __name__ == "__main__":
    main()
