#!/usr/bin/python3
"""Choose the particles whose C_m(t) the paper's circulation estimator samples
(cases/common/circulation.py): 100 of the ids of a LIGGGHTS text dump (the spun-up or settled
bed), at random with a seed, written as the LIGGGHTS command `group tracked id ...`.

  choose_tracked.py DUMP SEED OUT.in [--count 100]"""
import argparse
import random
import sys


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dump")
    p.add_argument("seed", type=int)
    p.add_argument("out")
    p.add_argument("--count", type=int, default=100)
    a = p.parse_args()
    with open(a.dump) as f:
        text = f.read()
    if "ITEM: ATOMS" not in text:
        sys.exit(f"choose_tracked.py: {a.dump}: no ITEM: ATOMS section")
    header, body = text.split("ITEM: ATOMS", 1)
    columns = body.splitlines()[0].split()
    if "id" not in columns:
        sys.exit(f"choose_tracked.py: {a.dump}: no id column")
    k = columns.index("id")
    ids = sorted({int(float(line.split()[k])) for line in body.splitlines()[1:] if line.strip()})
    random.seed(a.seed)
    chosen = sorted(random.sample(ids, min(a.count, len(ids))))
    with open(a.out, "w") as f:
        f.write(f"# {len(chosen)} randomly chosen particles (seed {a.seed}) for the paper's circulation estimator\n"
                f"group tracked id {' '.join(map(str, chosen))}\n")


if __name__ == "__main__":
    main()
