#!/usr/bin/python3
"""The paper's DEM parameters of cases/common/paper_dem.in: rfbcoating.params (kept under this
name for the scripts that import it). Run it to print them."""
from rfbcoating.params import PAPER_DEM, omega_for_G, read  # noqa: F401

if __name__ == "__main__":
    for key, value in sorted(read().items()):
        print("%-10s %.10g" % (key, value))
