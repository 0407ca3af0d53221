#!/usr/bin/python3
"""The case's contact law measured in DPMFoam itself: a particle hitting the wall and two particles
hitting each other, head on at --speed (default 0.5 m/s, the reference speed of contact_params.py),
no gravity, no gas force (coupled false), with this case's own kinematicCloudProperties (pair and
wall models, E, E_wall, alpha, collisionResolutionSteps). Two runs in a temporary folder:

  production: deltaT 1.5e-4 s with the cloud's own collision sub-cycles -> restitution
  resolved:   deltaT 2e-6 s (one sub-cycle)                              -> restitution, maximum overlap

and prints them against contact_params.py's prediction and our linear law's overlap (JSON with
--json). About 30 s.
"""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
D = 0.002


def read_vtp(path):
    text = open(path).read()
    def array(name):
        m = re.search(r"<DataArray[^>]*Name='%s'[^>]*>(.*?)</DataArray>" % name, text, re.S)
        return np.array(m.group(1).split(), dtype=float)
    return float(array("TimeValue")[0]), array("Points").reshape(-1, 3), array("U").reshape(-1, 3), array("origId")


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class %s; object %s; }\n" % text[0] + text[1])


def make_case(case, dt, end, speed, window, steps=None):
    write(os.path.join(case, "system", "blockMeshDict"), (("dictionary", "blockMeshDict"), """
convertToMeters 1;
vertices ((-0.005 -0.005 0) (0.005 -0.005 0) (0.005 0.005 0) (-0.005 0.005 0)
          (-0.005 -0.005 0.02) (0.005 -0.005 0.02) (0.005 0.005 0.02) (-0.005 0.005 0.02));
blocks (hex (0 1 2 3 4 5 6 7) (2 2 4) simpleGrading (1 1 1));
boundary ( walls { type wall; faces ((0 3 2 1) (4 5 6 7) (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); } );
"""))
    write(os.path.join(case, "system", "controlDict"), (("dictionary", "controlDict"), """
application DPMFoam; startFrom startTime; startTime 0; stopAt endTime; endTime %g; deltaT %g;
writeControl runTime; writeInterval 1; writeFormat ascii; writePrecision 12; timePrecision 10;
functions
{
    wallVelocity { type readFields; libs ("libfieldFunctionObjects.so"); fields (U.walls); }
    particles { type vtkCloud; libs ("liblagrangianFunctionObjects.so"); clouds (kinematicCloud);
                fields (origId U); format ascii; writeControl timeStep; writeInterval 1;
                timeStart %g; timeEnd %g; }
}
""" % (end, dt, window[0], window[1])))
    write(os.path.join(case, "system", "fvSchemes"), (("dictionary", "fvSchemes"), open(os.path.join(HERE, "system", "fvSchemes")).read().split("}", 1)[1]))
    write(os.path.join(case, "system", "fvSolution"), (("dictionary", "fvSolution"), """
solvers { p { solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0; } pFinal { $p; }
          "U.air.*" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-9; relTol 0; } }
PIMPLE { nOuterCorrectors 1; nCorrectors 1; nNonOrthogonalCorrectors 0; momentumPredictor no; pRefCell 0; pRefValue 0; }
"""))
    for name, cls, dims, bc in (("U.air", "volVectorField", "[0 1 -1 0 0 0 0]", "type noSlip;"),
                                ("U.walls", "volVectorField", "[0 1 -1 0 0 0 0]", "type fixedValue; value uniform (0 0 0);"),
                                ("p", "volScalarField", "[0 2 -2 0 0 0 0]", "type zeroGradient;"),
                                ("alpha.air", "volScalarField", "[0 0 0 0 0 0 0]", "type zeroGradient;")):
        zero = "(0 0 0)" if cls == "volVectorField" else ("1" if name == "alpha.air" else "0")
        write(os.path.join(case, "0", name), ((cls, name), "dimensions %s; internalField uniform %s; boundaryField { walls { %s } }\n" % (dims, zero, bc)))
    os.makedirs(os.path.join(case, "constant"), exist_ok=True)
    for f in ("transportProperties", "turbulenceProperties.air"):
        shutil.copy(os.path.join(HERE, "constant", f), os.path.join(case, "constant", f))
    write(os.path.join(case, "constant", "g"), (("uniformDimensionedVectorField", "g"), "dimensions [0 1 -2 0 0 0 0]; value (0 0 0);\n"))
    # the case's own cloud dictionary, with three injectors, no forces and no coupling
    cloud = open(os.path.join(HERE, "constant", "kinematicCloudProperties")).read()
    cloud = cloud.replace("coupled         true;", "coupled         false;")
    if steps is not None:
        cloud = re.sub(r"collisionResolutionSteps\s+[0-9.]+;", "collisionResolutionSteps %d;" % steps, cloud)
    cloud = re.sub(r"particleForces\s*\{.*?gravity;[^\n]*\n\s*\}", "particleForces {}", cloud, flags=re.S)
    inj = ""
    for name, pos, u in (("wall", "(-0.0025 0 0.004)", -speed), ("lower", "(0.0025 0 0.008)", speed / 2),
                         ("upper", "(0.0025 0 0.013)", -speed / 2)):
        write(os.path.join(case, "constant", name + "Positions"), (("vectorField", name + "Positions"), "(\n%s\n)\n" % pos))
        inj += ("%s { type manualInjection; massTotal 0; parcelBasisType fixed; nParticle 1; SOI 0; positionsFile \"%sPositions\";"
                " U0 (0 0 %r); sizeDistribution { type fixedValue; fixedValueDistribution { value 0.002; } } }\n" % (name, name, u))
    cloud = re.sub(r"injectionModels\s*\{.*?\n    \}\n", "injectionModels\n    {\n%s    }\n" % inj, cloud, count=1, flags=re.S)
    cloud = re.sub(r"patches\s*\(.*?\);", "patches ( walls { type rebound; e 0.9; mu 0; } );", cloud, count=1, flags=re.S)
    with open(os.path.join(case, "constant", "kinematicCloudProperties"), "w") as f:
        f.write(cloud)


def run(case):
    env = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"))
    for cmd in (["blockMesh", "-case", case], ["DPMFoam", "-case", case]):
        with open(os.path.join(case, "log." + cmd[0]), "w") as log:
            if subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, env=env).returncode != 0:
                sys.exit("contact_test.py: %s failed (%s)" % (cmd[0], os.path.join(case, "log." + cmd[0])))
    subs = re.findall(r"(\d+) move-collide subCycles", open(os.path.join(case, "log.DPMFoam")).read())
    frames = [read_vtp(p) for p in sorted(glob.glob(os.path.join(case, "postProcessing", "particles", "*.vtp")))]
    return frames, sorted(set(int(s) for s in subs))


def measure(frames, speed):
    by_id = lambda f, i: int(np.nonzero(f[3] == i)[0][0])
    last = frames[-1]
    # origId: injectors in the order wall, lower, upper
    w = lambda f: by_id(f, 0)
    lo, up = (lambda f: by_id(f, 1)), (lambda f: by_id(f, 2))
    e_wall = last[2][w(last)][2] / speed
    e_pair = (last[2][up(last)][2] - last[2][lo(last)][2]) / speed
    ov_wall = max(D / 2 - f[1][w(f)][2] for f in frames)
    ov_pair = max(D - abs(f[1][up(f)][2] - f[1][lo(f)][2]) for f in frames)
    return {"e_wall": float(e_wall), "e_pair": float(e_pair), "overlap_wall": float(ov_wall), "overlap_pair": float(ov_pair)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--speed", type=float, default=0.5)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--keep", help="run in this folder and keep it")
    ap.add_argument("--steps", type=int, help="collisionResolutionSteps instead of the case's")
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="fb-dpmfoam-contact-")
    out = {"speed": a.speed, "collisionResolutionSteps": a.steps or "the case's"}
    t_contact = 0.003 / a.speed  # both gaps are 3 mm, closing at --speed
    for label, dt in (("production", 1.5e-4), ("resolved", 2e-6)):
        case = os.path.join(work, label)
        make_case(case, dt, 2 * t_contact, a.speed,
                  (0.0, 2 * t_contact) if label == "production" else (0.9 * t_contact, 2 * t_contact), a.steps)
        frames, subs = run(case)
        m = measure(frames, a.speed)
        m["collision_subcycles"] = subs
        m["sub_step_s"] = dt / max(subs) if subs else dt
        out[label] = m
    pred = json.loads(subprocess.run([sys.executable, os.path.join(HERE, "contact_params.py"), "--json", "--v-ref", str(a.speed)],
                                     capture_output=True, text=True, check=True).stdout)
    out["predicted"] = {"e": 0.9, "overlap_pair": pred["checks"][2]["pp"]["overlap_hertz"], "overlap_wall": pred["checks"][2]["pw"]["overlap_hertz"],
                        "overlap_pair_linear_ours": pred["linear"]["pp"]["overlap"], "overlap_wall_linear_ours": pred["linear"]["pw"]["overlap"]}
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    if a.json:
        print(json.dumps(out, indent=1))
        return
    p = out["predicted"]
    for label in ("production", "resolved"):
        m = out[label]
        print("%-10s (sub-step %.3g s): e wall %.4f, pair %.4f; max overlap/d wall %.3f %%, pair %.3f %%" % (
            label, m["sub_step_s"], m["e_wall"], m["e_pair"], 100 * m["overlap_wall"] / D, 100 * m["overlap_pair"] / D))
    print("predicted: e 0.9; overlap/d wall %.3f %%, pair %.3f %% (ours, linear: %.3f %%, %.3f %%)" % (
        100 * p["overlap_wall"] / D, 100 * p["overlap_pair"] / D, 100 * p["overlap_wall_linear_ours"] / D,
        100 * p["overlap_pair_linear_ours"] / D))


if __name__ == "__main__":
    main()
