#!/usr/bin/python3
"""The figures of docs/method.md that docs/accuracy.md gives, measured with the command line and
with the tests that print them:

    /usr/bin/python3 scripts/method-figures.py build

- §5, the sweeps of each relaxation (relaxation-sweeps.csv): `globalcube scene NAME --size N
  [OPTIONS] -o s.vti`, then `globalcube solve s.vti -o r.vti --backend cpu --framebuffer R
  --tolerance T --acceleration A --json r.json` (its Iterations and the relaxation its Effects
  names);
- §6, the energy balance (energy-balance.csv): the same solve at --tolerance 1e-6, its
  EnergyBalanceError and TransportCorrection; and its totals against the Monte Carlo walk
  (monte-carlo-totals.csv): `globalcube montecarlo s.vti -o mc.vti --histories 4000000 --seed 5
  --json mc.json`;
- §7c, the hierarchy against the flat solve (hierarchy-convergence.csv): what
  `TestHierarchicalSolver --gtest_filter=HierarchicalSolver.ConvergesToTheFlatSolveAsTheThresholdsDecrease`
  prints;
- §7d, each shortcut against the full model (effects-tests.csv): the differences the Effects tests
  print (`TestEffects`).

Writes those files into docs/data/ (then scripts/benchmark-tables.py shows them); a failed
command is one error line, exit status 1, and leaves the files as they were.
"""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HISTORIES = 4000000
SEED = 5

# (what, scene, size, scene options, R, tolerance, accelerations): the cases of the relaxation.
RELAXATION = [
    ("lounge", "lounge", 32, [], 4, 1e-5, ["jacobi", "krylov", "diffusion", "auto"]),
    ("box, 16 mean free paths per voxel, albedo 0.999", "scattering-cube", 24,
     ["--beta", "384", "--albedo", "0.999"], 2, 1e-6, ["diffusion"]),
    ("box, 1 mean free path per voxel, albedo 0.6", "scattering-cube", 48,
     ["--beta", "48", "--albedo", "0.6"], 2, 1e-6, ["auto"]),
    ("box, 1 mean free path per voxel, albedo 0.7", "scattering-cube", 48,
     ["--beta", "48", "--albedo", "0.7"], 2, 1e-6, ["auto"]),
]

# (what, scene, size, scene options, R): the cases of the balance table.
BALANCE = [
    ("isothermal cube, kappa 1", "isothermal-cube", 12, [], 8),
    ("Burns & Christon", "burns-christon", 12, [], 8),
    ("scattering cube, beta 1, albedo 0.5", "scattering-cube", 12, [], 8),
    ("point source", "point-source", 12, [], 8),
    ("haze-block (opaque block in haze)", "haze-block", 12, [], 8),
    ("haze-block", "haze-block", 24, [], 8),
    ("wall (one-voxel opaque wall, haze albedo 0.5)", "wall", 12, [], 8),
    ("wall", "wall", 24, [], 8),
    ("wall, haze albedo 0", "wall", 12, ["--albedo", "0"], 8),
    ("wall, haze albedo 0", "wall", 24, ["--albedo", "0"], 8),
    ("scattering cube, albedo 0.8, Henyey-Greenstein g 0.7", "scattering-cube", 12,
     ["--albedo", "0.8", "--g", "0.7"], 8),
    ("box, 1 mean free path per voxel, albedo 0.5", "scattering-cube", 16, ["--beta", "16"], 2),
    ("the same, albedo 0.99", "scattering-cube", 16, ["--beta", "16", "--albedo", "0.99"], 2),
    ("the same, albedo 0.999", "scattering-cube", 16, ["--beta", "16", "--albedo", "0.999"], 2),
    ("box, 10 mean free paths per voxel, albedo 0.99", "scattering-cube", 16,
     ["--beta", "160", "--albedo", "0.99"], 2),
    ("the same, albedo 0.999", "scattering-cube", 16, ["--beta", "160", "--albedo", "0.999"], 2),
    ("lounge (RGB; the worst channel)", "lounge", 16, [], 8),
]

# The cases against the Monte Carlo walk.
MONTE_CARLO = [
    ("wall", "wall", 12, [], 8),
    ("haze-block", "haze-block", 12, [], 8),
    ("wall, haze albedo 0", "wall", 12, ["--albedo", "0"], 8),
    ("box, 1 mean free path per voxel, albedo 0.5", "scattering-cube", 16, ["--beta", "16"], 2),
    ("the same", "scattering-cube", 16, ["--beta", "16"], 8),
    ("the same, albedo 0.99", "scattering-cube", 16, ["--beta", "16", "--albedo", "0.99"], 2),
]


# The differences each Effects test prints (LargestDifference), in the order it prints them.
EFFECTS_TESTS = {
    "IdenticalChannelsAreSolvedAsOneWithTheThreeChannelAnswer": ["faces", "G"],
    "OnlyScatteringVoxelsRelaxWithTheFullModelsAnswer": ["faces", "G"],
    "NothingScatteringIsOneTransportPass": ["G", "faces"],
    "ThinVoxelsKeepOneIsotropicValueAndThickOnesSix": ["Radiosity", "G"],
    "ThePhaseFunctionOnlyWhereAnAnisotropyIsSet": ["faces", "faces, one voxel of g 0.5 against none"],
}


class MeasureError(Exception):
    pass


def run(command):
    """Run command; its standard output."""
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        lines = (result.stderr.strip() or result.stdout.strip()).splitlines()
        raise MeasureError(f"{' '.join(command)}: {lines[-1] if lines else 'failed'}")
    return result.stdout


def first(value):
    """The first channel's value of a summary number or list."""
    return value[0] if isinstance(value, list) else value


class Runs:
    """The scenes, solves and walks of the cases in a folder, each run once."""

    def __init__(self, globalcube, folder):
        self.globalcube = globalcube
        self.folder = folder
        self.results = {}

    def path(self, *key):
        return os.path.join(self.folder, "-".join(str(k) for k in key).replace(" ", ""))

    def scene(self, name, size, options):
        scene = self.path(name, size, *options) + ".vti"
        if not os.path.exists(scene):
            run([self.globalcube, "scene", name, "--size", str(size), *options, "-o", scene])
        return scene

    def summary(self, kind, name, size, options, framebuffer=None, tolerance=1e-6, acceleration="auto"):
        key = (kind, name, size, tuple(options), framebuffer, tolerance, acceleration)
        if key not in self.results:
            scene = self.scene(name, size, options)
            output = self.path(*key)
            if kind == "solve":
                command = ["solve", scene, "-o", output + ".vti", "--backend", "cpu", "--framebuffer",
                           str(framebuffer), "--tolerance", str(tolerance), "--acceleration", acceleration]
            else:
                command = ["montecarlo", scene, "-o", output + ".vti", "--histories", str(HISTORIES),
                           "--seed", str(SEED)]
            run([self.globalcube, *command, "--json", output + ".json"])
            with open(output + ".json") as file:
                self.results[key] = json.load(file)
        return self.results[key]


def write(name, header, rows):
    """docs/data/NAME, as the studies write their tables (strings quoted, numbers bare)."""
    path = os.path.join(ROOT, "docs", "data", name)
    with open(path + ".partial", "w", newline="") as file:
        writer = csv.writer(file, quoting=csv.QUOTE_NONNUMERIC, lineterminator="\n")
        writer.writerow(header)
        writer.writerows(rows)
    os.replace(path + ".partial", path)


def relaxation(effects):
    """The relaxation a run's Effects names ("Jacobi sweeps", ...)."""
    found = re.search(r"relaxed by ([^;]*)", effects)
    return found.group(1) if found else ""


def hierarchy_convergence(build):
    output = run([os.path.join(build, "bin", "TestHierarchicalSolver"),
                  "--gtest_filter=HierarchicalSolver.ConvergesToTheFlatSolveAsTheThresholdsDecrease"])
    rows = [[float(t), int(n), float(e)] for t, n, e in
            re.findall(r"threshold (\S+): (\d+) voxel leaves, RMS difference (\S+)", output)]
    if not rows:
        raise MeasureError("TestHierarchicalSolver printed no threshold")
    return rows


def effects_tests(build):
    output = run([os.path.join(build, "bin", "TestEffects"), "--gtest_filter=Effects.*"])
    rows = []
    for test, compared in EFFECTS_TESTS.items():
        block = re.search(r"\[ RUN      \] Effects\." + test + r"\n(.*?)\[       OK \]", output, re.S)
        if not block:
            raise MeasureError(f"TestEffects did not pass Effects.{test}")
        printed = re.findall(r"largest relative difference (\S+)", block.group(1))
        if len(printed) != len(compared):
            raise MeasureError(f"Effects.{test} printed {len(printed)} differences, not {len(compared)}")
        rows.extend([f"Effects.{test}", what, float(value)] for what, value in zip(compared, printed))
    return rows


def main(arguments):
    if len(arguments) != 1:
        raise MeasureError("usage: method-figures.py BUILD_DIR")
    build = os.path.abspath(arguments[0])
    with tempfile.TemporaryDirectory() as folder:
        runs = Runs(os.path.join(build, "bin", "globalcube"), folder)
        sweeps = []
        for what, name, size, options, framebuffer, tolerance, accelerations in RELAXATION:
            for acceleration in accelerations:
                result = runs.summary("solve", name, size, options, framebuffer, tolerance, acceleration)
                sweeps.append([what, name, size, " ".join(options), framebuffer, tolerance, acceleration,
                               result["Iterations"], result["Converged"], relaxation(result["Effects"])])
        balance = []
        for what, name, size, options, framebuffer in BALANCE:
            result = runs.summary("solve", name, size, options, framebuffer)
            smallest, largest = result["TransportCorrection"]
            balance.append([what, name, size, " ".join(options), framebuffer, result["Iterations"],
                            result["EnergyBalanceError"], smallest, largest])
        totals = []
        for what, name, size, options, framebuffer in MONTE_CARLO:
            walk = runs.summary("montecarlo", name, size, options)
            cube = runs.summary("solve", name, size, options, framebuffer)
            totals.append([what, name, size, " ".join(options), framebuffer, HISTORIES, SEED,
                           first(walk["TotalAbsorbedPower"]), first(walk["TotalEscapedPower"]),
                           first(cube["TotalAbsorbedPower"]), first(cube["TotalEscapedPower"])])
    hierarchy = hierarchy_convergence(build)
    effects = effects_tests(build)
    write("relaxation-sweeps.csv", ["case", "scene", "size", "scene_options", "framebuffer", "tolerance",
                                    "acceleration", "sweeps", "converged", "relaxation"], sweeps)
    write("energy-balance.csv", ["case", "scene", "size", "scene_options", "framebuffer", "iterations",
                                 "energy_balance_error", "smallest_transport_correction",
                                 "largest_transport_correction"], balance)
    write("monte-carlo-totals.csv", ["case", "scene", "size", "scene_options", "framebuffer", "histories",
                                     "seed", "monte_carlo_absorbed", "monte_carlo_escaped", "absorbed",
                                     "escaped"], totals)
    write("hierarchy-convergence.csv", ["threshold", "voxel_leaves", "rms_difference_radiosity"], hierarchy)
    write("effects-tests.csv", ["test", "compared", "largest_relative_difference"], effects)
    print("wrote relaxation-sweeps.csv, energy-balance.csv, monte-carlo-totals.csv, "
          "hierarchy-convergence.csv and effects-tests.csv in docs/data")


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except (MeasureError, OSError, KeyError) as error:
        print(f"method-figures: error: {error}", file=sys.stderr)
        sys.exit(1)
