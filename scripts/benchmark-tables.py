#!/usr/bin/python3
"""The measured tables of docs/benchmarks.md and docs/accuracy.md, written from docs/data/*.csv.

    /usr/bin/python3 scripts/benchmark-tables.py          # rewrite the tables in the docs
    /usr/bin/python3 scripts/benchmark-tables.py --check  # fail where a table is not what its CSV gives

A table stands between `<!-- table: KIND FILE [SCENE] -->` and `<!-- end table -->`: the table
KINDS gives from docs/data/FILE (of one scene, for the accuracy study's scene tables). The files
are what the studies write (`globalcube-bench STUDY --csv docs/data/FILE`), or the numbers of an
earlier run transcribed in the same columns; the docs say beside each table which command measured
it. Re-measuring is running that command and this script: no table is edited by hand. Every file of
docs/data is some table's.
"""
import csv
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCUMENTS = ["docs/benchmarks.md", "docs/accuracy.md"]
BEGIN = re.compile(r"^<!-- table: ([\w-]+) ([\w.-]+\.csv)(?: ([\w-]+))? -->$")
END = "<!-- end table -->"


class TableError(Exception):
    """A document or a CSV file that does not give a table: one line, exit status 1."""


def read(name):
    """The rows of docs/data/NAME as dicts (every value a string; empty where the run had none)."""
    path = os.path.join(ROOT, "docs", "data", name)
    try:
        with open(path, newline="") as file:
            return list(csv.DictReader(file))
    except OSError as error:
        raise TableError(f"cannot read {path}: {error.strerror}")


def number(value):
    return float(value)


# How a value is shown; an empty value (the run had none) stays empty.
def shown(format_value):
    return lambda value: "" if value in ("", "nan") else format_value(number(value))


def significant(digits):
    return shown(lambda x: f"{x:.{digits}g}")


def decimals(places):
    return shown(lambda x: f"{x:.{places}f}")


def whole(value):
    return "" if value == "" else str(int(number(value)))


def percent(x):
    """A fraction as a percentage: 3 significant digits, whole numbers from 100%."""
    x *= 100
    return f"{x:.0f}%" if abs(x) >= 100 else f"{x:.3g}%"


def scientific(x):
    """2 significant digits as 1.1e-5; 0 as 0."""
    if x == 0:
        return "0"
    mantissa, exponent = f"{x:.1e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def seconds(x):
    """Seconds as the accuracy tables give them: 2 decimals below 10 s, 1 from there."""
    return f"{x:.2f}" if x < 10 else f"{x:.1f}"


def seconds_to_100(x):
    """Seconds with 2 decimals below 100 s, 1 from there."""
    return f"{x:.2f}" if x < 100 else f"{x:.1f}"


def ratio(x):
    return f"{x:.2f}x"


def markdown(header, rows, align=None):
    """A markdown table; align: a ':--'/'--:'/':-:' per column (default '---')."""
    lines = ["| " + " | ".join(header) + " |"]
    lines.append("|" + "|".join(align or ["---"] * len(header)) + "|")
    for row in rows:
        lines.append("| " + " | ".join(row) + " |")
    return lines


# --- docs/benchmarks.md -----------------------------------------------------------------------


def flat(name):
    rows = [
        [r["size"], r["voxels"], significant(4)(r["rays_per_step"]), decimals(3)(r["seconds_per_step"]),
         significant(4)(r["rays_per_second"]), significant(4)(r["voxel_steps_per_second"]),
         decimals(1)(r["voxel_steps_per_ray"]), decimals(3)(r["balance_seconds"]),
         decimals(1)(r["peak_mib"])]
        for r in read(name)
    ]
    return markdown(["size", "voxels", "rays/step", "s/step", "rays/s", "voxel steps/s", "steps/ray",
                     "balance s", "peak MiB"], rows, ["--:"] * 9)


def scale(name):
    def error(value):
        return "" if value in ("", "nan") else percent(number(value))
    rows = [
        [r["scene"], r["size"], r["gather"], decimals(3)(r["seconds_per_step"]),
         significant(4)(r["rays_per_step"]), decimals(1)(r["steps_per_ray"]), whole(r["receivers"]),
         significant(4)(r["rays_per_second"]), decimals(3)(r["balance_seconds"]),
         decimals(1)(r["peak_mib"]), error(r["g_error_rms"]), error(r["g_error_max"])]
        for r in read(name)
    ]
    return markdown(["scene", "size", "gather", "s/step", "rays/step", "steps/ray", "receivers", "rays/s",
                     "balance s", "peak MiB", "G error (eq. 35)", "G max error"], rows,
                    [":--", "--:", ":--"] + ["--:"] * 9)


def backends(name):
    data = read(name)
    devices = {r["backend"]: r["device"] for r in data}
    lines = [
        f"Raw ray-march limit of the OpenGL context (64^3 float texture, 256 steps per fragment): "
        f"{significant(4)(data[0]['raw_limit_voxel_steps_per_second'])} voxel steps/s; the CPU "
        f"backend on {devices.get('cpu', '')}, the OpenGL backend on {devices.get('opengl', '')}.",
        "",
    ]
    rows = [
        [r["size"], r["backend"], significant(4)(r["rays_per_step"]), decimals(3)(r["seconds_per_step"]),
         significant(4)(r["voxel_steps_per_second"]), shown(lambda x: f"{100 * x:.1f}%")(r["fraction_of_raw_limit"]),
         shown(ratio)(r["speedup_over_cpu"]), decimals(1)(r["peak_mib"])]
        for r in data
    ]
    return lines + markdown(["size", "backend", "rays/step", "s/step", "voxel steps/s", "of raw", "vs CPU",
                             "peak MiB"], rows, ["--:", ":--"] + ["--:"] * 6)


def errors_or_reference(row, *columns):
    """The errors of a row; '(reference)' for the reference's row, which has none."""
    if all(row[column] == "" for column in columns):
        return ["(reference)"] + [""] * (len(columns) - 1)
    return [shown(percent)(row[column]) for column in columns]


def threshold(name):
    rows = [
        [r["threshold"], decimals(2)(r["seconds"]), shown(ratio)(r["speedup"]), whole(r["voxel_leaves"])]
        + errors_or_reference(r, "error_radiosity", "error_incident_radiation")
        for r in read(name)
    ]
    return markdown(["threshold", "seconds", "speed-up", "voxel leaves", "error Radiosity", "error G"], rows)


def framebuffer(name):
    rows = [
        [r["framebuffer"], decimals(2)(r["seconds"])]
        + errors_or_reference(r, "error_radiosity", "error_incident_radiation")
        for r in read(name)
    ]
    return markdown(["R", "seconds", "error Radiosity", "error G"], rows)


def relaxation_runs(data):
    """The steps of `bench table1` as runs of one level with the same elements, coarsest level
    first: (level, first step, last step, elements, fastest, slowest). A table of such runs (the
    transcription of an earlier run) is read as it is."""
    if "first_step" in data[0]:
        return [(r["level"], r["first_step"], r["last_step"], r["elements"], number(r["min_seconds"]),
                 number(r["max_seconds"])) for r in data]
    runs = []
    for level in sorted({r["level"] for r in data}, key=int, reverse=True):
        for r in (r for r in data if r["level"] == level):
            t = number(r["seconds"])
            if runs and runs[-1][0] == level and runs[-1][3] == r["elements"]:
                last = runs[-1]
                runs[-1] = (level, last[1], r["step"], last[3], min(last[4], t), max(last[5], t))
            else:
                runs.append((level, r["step"], r["step"], r["elements"], t, t))
    return runs


def table1(name):
    rows = []
    for level, first, last, elements, fastest, slowest in relaxation_runs(read(name)):
        steps = first if first == last else f"{first}–{last}"
        time = f"{fastest:g}" if fastest == slowest else f"{fastest:g}–{slowest:g}"
        rows.append([level, steps, elements, time])
    return markdown(["level", "relaxation steps", "elements", "seconds per step"], rows,
                    ["--:", "--:", "--:", "--:"])


METHOD_NAMES = {"jacobi": "Jacobi", "krylov": "GMRES", "diffusion": "diffusion-preconditioned GMRES",
                "auto": "Auto"}


def albedo(name):
    data = read(name)
    methods = list(dict.fromkeys(r["method"] for r in data))
    albedos = list(dict.fromkeys(r["albedo"] for r in data))
    with_differences = any(r["difference_to_first_method"] != "" for r in data[1:])
    header = ["albedo"] + [f"{METHOD_NAMES[m]} sweeps (s)" for m in methods]
    if with_differences:
        header.append(f"largest difference to {METHOD_NAMES[methods[0]]} (2-norm)")
    header.append("centre S / limit")
    rows = []
    for a in albedos:
        of = {r["method"]: r for r in data if r["albedo"] == a}
        row = [a]
        for m in methods:
            time = shown(lambda x: f"{x:.1f}" if x < 10 else f"{x:.0f}")(of[m]["seconds"])
            row.append(of[m]["sweeps"] + (f" ({time})" if time else ""))
        if with_differences:
            row.append(scientific(max(number(of[m]["difference_to_first_method"]) for m in methods[1:])))
        row.append(decimals(6)(of[methods[0]]["centre_over_limit"]))
        rows.append(row)
    return markdown(header, rows)


def effects(name):
    rows = [
        [r["shortcut"], r["scene"], decimals(2)(r["seconds"]), decimals(2)(r["full_model_seconds"]),
         shown(ratio)(r["speedup"]), f"{r['sweeps']} ({r['full_model_sweeps']})",
         shown(scientific)(r["largest_relative_difference_g"])]
        for r in read(name)
    ]
    return markdown(["shortcut", "scene", "with (s)", "full model (s)", "speedup", "sweeps (full)",
                     "G difference"], rows)


def monte_carlo(name):
    """`bench montecarlo`: a row per scene and method; the walk's time to the row's error."""
    rows = []
    for r in read(name):
        if r["method"] == "truth":
            method = f"truth walk ({significant(3)(r['histories'])} histories)"
            error = f"(its own {shown(percent)(r['truth_error'])})"
        else:
            method = r["method"] + (f" (R {r['framebuffer']}, {r['hierarchy_levels']} levels)"
                                    if r["framebuffer"] else " to the target")
            error = shown(percent)(r["rms_error_g"])
        # A walk to the target that no walk matched has no time (it needs more histories than
        # the truth has).
        unmatched = r["method"] == "monte-carlo" and r["walk_histories"] == ""
        rows.append([scene_label(r), method, "" if unmatched else shown(seconds_to_100)(r["seconds"]), error,
                     significant(3)(r["walk_histories"]), shown(seconds_to_100)(r["walk_seconds_at_error"]),
                     shown(lambda x: f"{x:.2g}x")(r["speedup"])])
    return markdown(["scene", "method", "seconds", "RMS G vs truth", "walk histories", "walk seconds",
                     "walk s / cube s"], rows, [":--", ":--"] + ["--:"] * 5)


def mpi(name):
    """`bench mpi`: a row per run and configuration (ranks x threads)."""
    rows = []
    for r in read(name):
        levels = int(number(r["levels"]))
        rows.append([f"{r['scene']} {r['size']}^3" + (f", {levels} levels" if levels else ", flat"),
                     f"{r['ranks']} x {r['threads']}", decimals(1)(r["seconds"]),
                     decimals(1)(r["setup_seconds"]), whole(r["sweeps"]),
                     decimals(3)(r["seconds_per_sweep"]),
                     shown(lambda x: f"{x * 1000:.2f}")(r["exchange_seconds_per_sweep"]),
                     shown(lambda x: f"{100 * x:.2f}%")(r["exchange_share_of_sweep"]),
                     shown(lambda x: f"{x / 1048576:.2f}")(r["bytes_received_per_sweep"]),
                     decimals(3)(r["load_imbalance"]), decimals(0)(r["peak_memory_mib_per_rank"]),
                     shown(lambda x: f"{x:.2f}x")(r["speedup"])])
    return markdown(["run", "ranks x threads", "seconds", "setup s", "sweeps", "s per sweep",
                     "exchange ms per sweep", "exchange / sweep", "MiB received per sweep",
                     "load imbalance", "peak MiB per rank", "speedup"], rows, [":--", ":--"] + ["--:"] * 10)


# The model's assumptions beyond the measured run: a node's network rate, and one rank per node.
NETWORK_BYTES_PER_SECOND = 12.5e9


def mpi_model(name, scene):
    """Strong scaling of a flat run of SCENE to 64-1024 ranks at 256^3 and 512^3, from its
    1 x 1 and 2 x 1 rows of `bench mpi`: a sweep's gather per rank scales as N^4 / P (receivers x
    rays of about N steps) times the measured load imbalance; every rank receives (P - 1) / P of
    the grid's faces per sweep (the measured bytes per voxel); the setup is Amdahl's law from its
    two measured times (its serial part scaled as the voxels, its divided part as the gather);
    every rank holds the whole run (the measured peak memory per voxel, the process's own
    included)."""
    rows = {(r["ranks"], r["threads"]): r for r in read(name)
            if r["scene"] == scene and int(number(r["levels"])) == 0}
    one, two = rows[("1", "1")], rows[("2", "1")]
    n = number(one["size"])
    voxels = n ** 3
    gather = number(one["seconds_per_sweep"]) / (voxels * n)  # seconds per voxel and step of N
    imbalance = number(two["load_imbalance"])
    face_bytes = 2 * number(two["bytes_received_per_sweep"]) / voxels  # per voxel
    serial = max(0.0, 2 * number(two["setup_seconds"]) - number(one["setup_seconds"]))
    divided = number(one["setup_seconds"]) - serial
    sweeps = number(one["sweeps"])
    memory = number(one["peak_memory_mib_per_rank"]) / voxels  # MiB per voxel
    out = []
    for size in (256, 512):
        scale = (size / n) ** 3
        for ranks in (64, 256, 1024):
            sweep = gather * size ** 4 / ranks * imbalance
            received = (ranks - 1) / ranks * size ** 3 * face_bytes
            exchange = received / NETWORK_BYTES_PER_SECOND
            setup = serial * scale + divided * scale * (size / n) / ranks
            total = setup + sweeps * (sweep + exchange)
            out.append([f"{size}^3", str(ranks), f"{sweep:.3g}", f"{received / 1048576:.0f}",
                        f"{exchange:.3g}", f"{100 * exchange / (sweep + exchange):.2g}%",
                        f"{setup:.3g}", f"{total / 3600:.2g}",
                        f"{memory * size ** 3 / 1024:.3g}"])
    return markdown(["grid", "ranks", "gather s per sweep", "MiB received per sweep",
                     "exchange s per sweep", "exchange / sweep", "setup s", "solve hours",
                     "GiB per rank"], out, [":--"] + ["--:"] * 8)


# --- docs/accuracy.md -------------------------------------------------------------------------


def accuracy_scene(name, scene):
    """A scene's rows of `bench accuracy`, the reference first."""
    data = [r for r in read(name) if r["scene"] == scene and r["group"] != "monte-carlo"]
    if not data:
        raise TableError(f"docs/data/{name} has no rows of scene {scene}")
    reference = data[0]["setting"]
    rows = []
    for r in data:
        setting = r["setting"] + (f" (= {r['same_as']})" if r["same_as"] else "")
        if r["group"] == "reference" or r["same_as"] == reference:
            scores = ["(reference)", "", "", ""]
        else:
            scores = [shown(percent)(r[c]) for c in ("rms_error_g", "max_error_g", "rms_error_radiosity",
                                                     "max_error_radiosity")]
        pareto = "**x**" if r["pareto"] == "1" else ""
        rows.append([setting, shown(seconds)(r["seconds"]), shown(seconds)(r["cpu_seconds"]), whole(r["steps"]),
                     decimals(0)(r["peak_mib"])] + scores + [pareto])
    return markdown(["setting", "seconds", "CPU s", "steps", "peak MiB", "RMS G", "max G", "RMS Radiosity",
                     "max Radiosity", "Pareto"], rows, [":--"] + ["--:"] * 8 + [":-:"])


def scene_label(r):
    return f"{r['scene']} {r['size']}^3"


def accuracy_presets(name):
    data = read(name)
    presets = [r for r in data if r["group"] == "preset"]
    precise = {r["scene"]: number(r["cpu_seconds"]) for r in presets if r["setting"] == "preset precise"}
    rows = []
    for preset in ("draft", "balanced", "precise", "reference"):
        for r in (r for r in presets if r["setting"] == "preset " + preset):
            if r["same_as"].startswith("reference"):
                scores = ["(its reference)", "", ""]
            else:
                scores = [shown(percent)(r[c]) for c in ("rms_error_g", "max_error_g", "rms_error_radiosity")]
            cost = number(r["cpu_seconds"]) / precise[r["scene"]]
            rows.append([preset.capitalize(), scene_label(r)] + scores
                        + [shown(seconds_to_100)(r["seconds"]), shown(seconds_to_100)(r["cpu_seconds"]),
                           f"{cost:.2f}" if cost < 10 else f"{cost:.0f}"])
    return markdown(["preset", "scene", "RMS G", "max G", "RMS Radiosity", "seconds", "CPU s",
                     "cost / Precise (CPU s)"], rows, [":--", ":--"] + ["--:"] * 6)


def accuracy_monte_carlo(name):
    rows = [
        [scene_label(r), re.sub(r"^monte carlo ", "", r["setting"]), shown(percent)(r["rms_error_g"]),
         shown(percent)(r["max_error_g"]), shown(percent)(r["standard_error_g"])]
        for r in read(name) if r["group"] == "monte-carlo"
    ]
    return markdown(["scene", "Monte Carlo", "reference's G against it (RMS)", "(max)",
                     "its standard error (RMS)"], rows, [":--", ":--", "--:", "--:", "--:"])


# --- the method's figures (docs/accuracy.md; scripts/method-figures.py measures them) ---------


def grid(r):
    return f"{r['size']}^3"


def relaxation_sweeps(name):
    rows = [[r["case"], grid(r), r["framebuffer"], significant(3)(r["tolerance"]), r["acceleration"], r["sweeps"],
             r["relaxation"]] for r in read(name)]
    return markdown(["case", "grid", "R", "tolerance", "Acceleration", "sweeps", "what relaxed"], rows)


def energy_balance(name):
    rows = [[r["case"], grid(r), r["framebuffer"], shown(lambda x: f"{x:.1e}")(r["energy_balance_error"]),
             f"{number(r['smallest_transport_correction']):.3f} .. {number(r['largest_transport_correction']):.3f}"]
            for r in read(name)]
    return markdown(["scene", "grid", "R", "balance", "correction"], rows)


def monte_carlo_totals(name):
    def against(cube, walk):
        return f"{100 * (number(cube) / number(walk) - 1):+.1f}%"

    rows = [[r["case"], grid(r), r["framebuffer"], significant(4)(r["monte_carlo_absorbed"]),
             against(r["absorbed"], r["monte_carlo_absorbed"]), significant(4)(r["monte_carlo_escaped"]),
             against(r["escaped"], r["monte_carlo_escaped"])] for r in read(name)]
    return markdown(["scene", "grid", "R", "Monte Carlo absorbed", "global cube", "Monte Carlo escaped",
                     "global cube"], rows)


def hierarchy_convergence(name):
    rows = [[r["threshold"], r["voxel_leaves"], shown(scientific)(r["rms_difference_radiosity"])]
            for r in read(name)]
    return markdown(["threshold", "voxel leaves (of 4096)", "RMS difference of Radiosity"], rows)


def effects_tests(name):
    rows = [[f"`{r['test']}`", r["compared"], shown(scientific)(r["largest_relative_difference"])]
            for r in read(name)]
    return markdown(["test", "compared", "largest relative difference"], rows)


KINDS = {
    "flat": flat,
    "scale": scale,
    "backends": backends,
    "threshold": threshold,
    "framebuffer": framebuffer,
    "table1": table1,
    "albedo": albedo,
    "effects": effects,
    "monte-carlo": monte_carlo,
    "mpi": mpi,
    "mpi-model": mpi_model,
    "accuracy-scene": accuracy_scene,
    "accuracy-presets": accuracy_presets,
    "accuracy-monte-carlo": accuracy_monte_carlo,
    "relaxation-sweeps": relaxation_sweeps,
    "energy-balance": energy_balance,
    "monte-carlo-totals": monte_carlo_totals,
    "hierarchy-convergence": hierarchy_convergence,
    "effects-tests": effects_tests,
}


def rewrite(path, used):
    """The document at path with its tables as their files give them; the files go into used."""
    with open(os.path.join(ROOT, path)) as file:
        lines = file.read().split("\n")
    out = []
    n = 0
    while n < len(lines):
        out.append(lines[n])
        begin = BEGIN.match(lines[n])
        n += 1
        if not begin:
            if lines[n - 1].startswith("<!-- table:"):
                raise TableError(f"{path}:{n}: not <!-- table: KIND FILE [SCENE] -->: {lines[n - 1]}")
            continue
        kind, name, scene = begin.groups()
        if kind not in KINDS:
            raise TableError(f"{path}:{n}: no kind of table '{kind}' (known: {', '.join(KINDS)})")
        end = next((m for m in range(n, len(lines)) if lines[m] == END), None)
        if end is None:
            raise TableError(f"{path}:{n}: the table has no '{END}'")
        used.add(name)
        out.extend(KINDS[kind](name, scene) if scene else KINDS[kind](name))
        out.append(END)
        n = end + 1
    return "\n".join(out)


def main(arguments):
    if arguments not in ([], ["--check"]):
        raise TableError("usage: benchmark-tables.py [--check]")
    used = set()
    documents = {path: rewrite(path, used) for path in DOCUMENTS}
    unused = sorted(set(f for f in os.listdir(os.path.join(ROOT, "docs", "data")) if f.endswith(".csv")) - used)
    if unused:
        raise TableError("files of docs/data that no table shows: " + ", ".join(unused))
    stale = []
    for path, text in documents.items():
        with open(os.path.join(ROOT, path)) as file:
            if file.read() != text:
                stale.append(path)
    if arguments == ["--check"]:
        if stale:
            raise TableError("the tables of " + ", ".join(stale) + " are not what docs/data gives "
                             "(/usr/bin/python3 scripts/benchmark-tables.py rewrites them)")
        print("the tables of " + ", ".join(DOCUMENTS) + " are what docs/data gives")
        return
    for path in stale:
        with open(os.path.join(ROOT, path), "w") as file:
            file.write(documents[path])
    print("rewrote the tables of " + ", ".join(stale) if stale else "the tables are up to date")


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except TableError as error:
        print(f"benchmark-tables: error: {error}", file=sys.stderr)
        sys.exit(1)
    except KeyError as error:
        print(f"benchmark-tables: error: a file of docs/data has no column {error}", file=sys.stderr)
        sys.exit(1)
    except ValueError as error:
        print(f"benchmark-tables: error: a value in docs/data is not a number ({error})", file=sys.stderr)
        sys.exit(1)
