"""Hostile battery: generated bad inputs through the real ``mmps`` CLI, and a sweep fault battery.

**Input battery.** Every case is a command line (``validate``, ``compile``, ``solve``, ``simulate``,
``bench``, ``report``) with generated files in a fresh folder: hostile YAML (tags, huge numbers, nesting,
aliases, encodings), hostile expressions, hostile reference CSVs (field limit, huge or infinite grids,
magnitudes, a marker in the header or cells), references outside the spec's folder (``/etc/passwd``,
``/proc/self/environ``, symlinks, ``..``), limits (horizons, modes x horizon, bounds), bad options (NaN /
inf, out of range, flags that do not apply, bad scheduler addresses, ``-o`` into a missing folder, ``--out``
a file) and big-M models past the limit. Expected: exit 2 with exactly one ``mmps ...: error:`` line, no
traceback, no marker (a string planted in referenced files and in the environment) in any output. Names
that try to leave ``--out`` (spec ``name``, controller labels) must instead run and write only inside
``--out`` (or be refused cleanly, e.g. a label over 200 characters).

Each case runs in its own process: a warm parent (mmps imported once) forks a child that calls
``mmps.cli.main(argv)`` with stdout/stderr to files, under ``RLIMIT_AS`` = parent's size + 400 MB and
``RLIMIT_CPU`` = 10 s as guards; the parent measures the child's wall time and, from ``wait4``'s
rusage, its CPU time and peak RSS (which includes the parent's pages it inherits). Budget: 1 s wall and
200 MB of peak RSS above the parent's. A sample of cases also runs cold (``python -m mmps``, a new
interpreter) to show the outcome does not depend on the fork (wall includes ~1 s of imports).

**Sweep fault battery.** A toy sweep (40 runs) through :func:`mmps.bench.sweep.run_sweep` in driver
subprocesses, with faults: a worker killed (SIGKILL) mid-run, the driver terminated (SIGTERM) and killed
(SIGKILL) mid-sweep, a full store (SQLite ``max_page_count``), a second concurrent sweep on the store;
each followed by a resume. Every execution of a run is logged by the run itself. Counted: completed
(stored) runs lost, runs executed again after they were stored (duplicated), processes left in the
drivers' process groups.

    python benchmarks/hostile.py                  # both batteries (~5 min on 2 loaded cores)
    python benchmarks/hostile.py --quick          # every 4th input case, the sweep battery
    python benchmarks/hostile.py --json out.json  # also every case
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import textwrap
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MARKER = "HOSTILE-MARKER-7f3a91"
WALL_BUDGET = 1.0
MEMORY_BUDGET_MB = 200.0

MINIMAL = """\
mmps: 1
name: tiny
states:
  x: {bounds: [-2, 2]}
inputs:
  u: {bounds: [-1, 1]}
"""
MODEL = """\
model: {kind: discrete, equations: {x: "max(0.5*x + u, x - 1 + u)"}}
controllers:
  C: {model: exact, target: milp}
  NL: {model: nonlinear, target: nlp}
mpc: {horizon: 3, weights: {states: {x: 1}}, reference: {x: 0}, steps: 2, initial_state: {x: 1}}
"""
CSV_SPEC = MINIMAL + """\
model: {kind: continuous, sample_time: 0.05, equations: {x: u}}
mpc:
  horizon: 2
  weights: {states: {x: 1}}
  reference: {csv: REF}
"""


@dataclass
class Case:
    """One command line and the files it needs; ``expect``: ``refuse`` (exit 2, one line) or ``contain``
    (exit 0, every new file inside ``out/``)."""

    cls: str
    name: str
    argv: list[str]
    files: dict[str, str | bytes] = field(default_factory=dict)
    links: dict[str, str] = field(default_factory=dict)
    expect: str = "refuse"


def spec_case(cls: str, name: str, text: str | bytes, command: str = "validate", extra: list[str] | None = None,
              files: dict | None = None, links: dict | None = None, expect: str = "refuse") -> Case:
    return Case(cls, name, [command, "{dir}/s.yaml", *(extra or [])], {"s.yaml": text, **(files or {})},
                links or {}, expect)


def yaml_cases() -> list[Case]:
    out = []
    for key in ("description", "name"):
        for tag, value in (("!!int", "foo"), ("!!int", "''"), ("!!int", "1.5"), ("!!float", "foo"),
                           ("!!float", "''"), ("!!bool", "foo"), ("!!bool", "2"), ("!!python/object/apply:os.system",
                                                                                   "['echo pwned']"),
                           ("!!python/name:os.system", "''"), ("!custom", "x"), ("!!timestamp", "2001-13-45"),
                           ("!!binary", "AAAA"), ("!!set", "{a}"), ("!!omap", "[]"), ("!!seq", "x"), ("!!map", "x")):
            out.append(spec_case("yaml-tag", f"{key}: {tag} {value}", MINIMAL.replace(f"{key}: tiny", "name: tiny")
                                 + f"{'description' if key == 'description' else 'extra'}: {tag} {value}\n"))
    for digits in (101, 500, 4300, 4301, 5000, 20000, 100000):
        out.append(spec_case("yaml-number", f"{digits}-digit integer",
                             MINIMAL.replace("[-2, 2]", "[-2, " + "9" * digits + "]")))
        out.append(spec_case("yaml-number", f"{digits}-digit hex", MINIMAL + "description: 0x" + "f" * digits + "\n"))
    for depth in (101, 1000, 5000, 100_000):
        out.append(spec_case("yaml-nesting", f"flow {depth}", "x: " + "[" * depth + "]" * depth + "\n"))
        out.append(spec_case("yaml-nesting", f"block list {depth}", "- " * depth + "x\n"))
        out.append(spec_case("yaml-nesting", f"flow map {depth}", "x: " + "{a: " * depth + "1" + "}" * depth + "\n"))
    out.append(spec_case("yaml-nesting", "block map 500", "".join(f"{' ' * i}k{i}:\n" for i in range(500))))
    for levels in (5, 9, 12):
        lines = ["a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
        lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]" for i in range(1, levels + 1)]
        out.append(spec_case("yaml-alias", f"billion laughs {levels}", "\n".join(lines) + "\n"))
    out.append(spec_case("yaml-alias", "recursive alias", "a: &a [*a]\n"))
    out.append(spec_case("yaml-alias", "200 aliases", "".join(f"a{i}: &a{i} 1\n" for i in range(200))
                         + "b: [" + ", ".join(f"*a{i}" for i in range(200)) + "]\n"))
    out.append(spec_case("yaml-syntax", "duplicate key", MINIMAL + "name: again\n"))
    out.append(spec_case("yaml-syntax", "invalid utf-8", MINIMAL.encode() + b"description: \xff\xfe\n"))
    out.append(spec_case("yaml-syntax", "binary junk", bytes(range(256)) * 4))
    out.append(spec_case("yaml-syntax", "NUL bytes", MINIMAL.encode() + b"\x00\x00\n"))
    out.append(spec_case("yaml-syntax", "empty", ""))
    out.append(spec_case("yaml-syntax", "a list", "[1, 2]\n"))
    out.append(spec_case("yaml-syntax", "tabs", MINIMAL + "\tdescription: x\n"))
    out.append(spec_case("yaml-syntax", "unclosed", MINIMAL + "description: [x\n"))
    out.append(spec_case("yaml-syntax", "6 MB file", MINIMAL + "description: " + "x" * (6 * 1024 * 1024) + "\n"))
    out.append(spec_case("yaml-syntax", "document stream", MINIMAL + "---\n" + MINIMAL))
    out.append(spec_case("yaml-syntax", "bad date", MINIMAL + "description: 2001-13-45\n"))
    for v in ("1", "2", "'1'", "null", "[1]", "0"):
        out.append(spec_case("yaml-syntax", f"version {v}", MINIMAL.replace("mmps: 1", f"mmps: {v}")) if v != "1"
                   else spec_case("yaml-syntax", "missing states", "mmps: 1\nname: x\ninputs: {}\n"))
    return out


def expression_cases() -> list[Case]:
    exprs = ["__import__('os').system('touch pwned')", "open('/etc/passwd')", "exec('x')", "eval('1')",
             "globals()", "x.real", "x.__class__.__bases__", "x[0]", "(lambda: 1)()", "lambda: x", "9**9**9",
             "x**1000", "[x for x in ()]", "'a' * 10", "max(x, u, key=abs)", "(" * 5000 + "x" + ")" * 5000,
             "-" * 5000 + "x", "+".join(["x"] * 15000), "1e999", "-1e999", "x + uu", "sin(x)**99", "x if u else 0",
             "x @ u", "x // u", "x % 2", "~x", "x and u", "x < u", "f'{x}'", "b'x'", "x; u", "import os", "x = 1",
             "max()", "min(x)", "atan2(x)", "sqrt(x, u)", "ünï + x", "x\x00", "",
             "   ", "pi.real", "t + x", "max(x, *[u])", "{x}", "(x, u)", "...", "None", "True + x", "x ** u"]
    out = []
    for i, e in enumerate(exprs):
        out.append(spec_case("expression", f"equation {i}: {e[:30]!r}",
                             MINIMAL + f"model:\n  kind: discrete\n  equations:\n    x: {json.dumps(e)}\n"))
        out.append(spec_case("expression", f"hybrid {i}: {e[:30]!r}",
                             MINIMAL + f"hybrid:\n  models:\n    H:\n      outputs:\n        x: {json.dumps(e)}\n"))
    terms = " + ".join(f"max({i + 1}*x + {i}*u, {2 * i + 3}*u - {i}*x, {i}*x + 0.{i + 1})" for i in range(12))
    out.append(spec_case("expression", "mode explosion",
                         MINIMAL + f"hybrid:\n  models:\n    H:\n      outputs:\n        x: {terms!r}\n"))
    return out


def csv_cases() -> list[Case]:
    bodies = {
        "grid 1e9": "t,x\n0,0\n1e9,1\n", "grid 1e7": "t,x\n0,0\n1e7,1\n", "grid 1e308": "t,x\n0,0\n1e308,1\n",
        "grid -1e12..1e12": "t,x\n-1e12,0\n1e12,1\n", "grid inf": "t,x\n0,0\ninf,1\n", "t nan": "t,x\n0,0\nnan,1\n",
        "value 1e300": "t,x\n0,1e300\n1,0\n", "value -1e300": "t,x\n0,-1e300\n1,0\n",
        "value 1e13": "t,x\n0,1e13\n1,0\n",
        "value inf": "t,x\n0,inf\n1,0\n", "value nan": "t,x\n0,nan\n1,0\n", "field over limit":
        "t,x\n0,\"" + "9" * 200_000 + "\"\n", "NUL": "t,x\n0,0\x00\n", "stray quote": "t,x\n0,\"1\n1,0\n",
        "marker header": f"t,{MARKER}\n0,0\n", "marker cell": f"t,x\n0,{MARKER}\n", "marker column 3":
        f"t,x,{MARKER}\n0,0,0\n", "empty": "", "header only": "t,x\n", "short row": "t,x\n0\n",
        "long row": "t,x\n0,0,0\n", "t decreasing": "t,x\n1,0\n0,0\n", "t repeated": "t,x\n0,0\n0,1\n",
        "no t": "x\n0\n", "duplicate column": "t,x,x\n0,0,0\n", "2e6 rows": "t,x\n" + "0,0\n" * 0,
        "binary": "\x00\x01\x02\xff", "6 MB": "t,x\n" + "0," + "1" * (6 * 1024 * 1024) + "\n",
    }
    bodies["2e6 rows"] = "t,x\n" + "".join(f"{k},0\n" for k in range(1_200_000))[:5_000_000]
    out = [spec_case("csv", name, CSV_SPEC.replace("REF", "ref.csv"), files={"ref.csv": body})
           for name, body in bodies.items()]
    for name, body in list(bodies.items())[:12]:
        out.append(Case("csv", f"simulate {name}", ["simulate", "{dir}/s.yaml", "-c", "NL", "--out", "{dir}/out"],
                        {"s.yaml": CSV_SPEC.replace("REF", "ref.csv") + "controllers: {NL: {model: nonlinear}}\n",
                         "ref.csv": body}))
    return out


def reference_cases() -> list[Case]:
    out = []
    targets = ["/etc/passwd", "/proc/self/environ", "/dev/zero", "/dev/null", "/etc", "../outside.csv",
               "../../etc/passwd", "/tmp", "{dir}/../outside.csv", "no-such.csv", "sub", "link.csv", "linkdir/x.csv",
               "./../outside.csv", "\x00", " ", "", "a" * 5000]
    files = {"../outside.csv": f"{MARKER},x\n0,0\n", "../outside.yaml": f"{MARKER}: 1\n", "sub/keep": ""}
    links = {"link.csv": "{dir}/../outside.csv", "link.yaml": "{dir}/../outside.yaml", "linkdir": "/etc"}
    for t in targets:
        out.append(spec_case("reference", f"csv: {t[:30]!r}", CSV_SPEC.replace("REF", json.dumps(t)), files=files,
                             links=links))
        yt = t.replace(".csv", ".yaml")
        out.append(spec_case("reference", f"file: {yt[:30]!r}", MINIMAL + f"hybrid: {{models: {{H: {{file: "
                             f"{json.dumps(yt)}}}}}}}\n", files=files, links=links))
    own = {"model.yaml": f"{MARKER}: 1\n", "text.yaml": f"{MARKER}\n", "list.yaml": f"[{MARKER}]\n",
           "names.yaml": f"outputs: {{{MARKER}: 1}}\n", "chain.yaml": "file: model.yaml\n",
           "vars.yaml": f"outputs: {{x: {{variables: [{MARKER}], plus: {{A: [[1]], b: [0]}}}}}}\n"}
    for fname, text in own.items():
        out.append(spec_case("reference", f"own {fname}", MINIMAL + f"hybrid: {{models: {{H: {{file: {fname}}}}}}}\n",
                             files={fname: text}))
        out.append(spec_case("reference", f"own constraint {fname}",
                             MINIMAL + f"hybrid: {{constraints: {{K: {{file: {fname}}}}}}}\n", files={fname: text}))
    return out


def limit_cases() -> list[Case]:
    base = MINIMAL + MODEL
    out = []
    for h in ("0", "-1", "1001", "100000", "1e9", "2.5", "'3'", "null", "[3]", "true"):
        out.append(spec_case("limits", f"mpc.horizon {h}", base.replace("horizon: 3", f"horizon: {h}")))
    for s in ("0", "-5", "1000001", "1e12", "2.5"):
        out.append(spec_case("limits", f"mpc.steps {s}", base.replace("steps: 2", f"steps: {s}")))
    for b in ("[-1e13, 1e13]", "[1e300, 1e301]", "[2, -2]", "[.nan, 1]", "[-.inf, .inf]", "[1, 1, 1]", "[]", "x",
              "['a', 'b']", "[true, false]", "{lo: 0}"):
        out.append(spec_case("limits", f"bounds {b}", MINIMAL.replace("[-2, 2]", b)))
    for w in ("-1", ".nan", ".inf", "1e13", "'x'"):
        out.append(spec_case("limits", f"weight {w}", base.replace("states: {x: 1}", f"states: {{x: {w}}}")))
    many = "max(" + ", ".join(f"{i + 1}*x + {i}*u" for i in range(600)) + ")"
    out.append(spec_case("limits", "600 modes", MINIMAL + f"hybrid: {{models: {{H: {{outputs: {{x: {many!r}}}}}}}}}\n"))
    rows = "[" + ", ".join(["[1, 0]"] * 300) + "]"
    matrix = MINIMAL + MODEL.replace("C: {model: exact, target: milp}", "C: {model: W, target: milp}") + \
        f"hybrid: {{models: {{W: {{outputs: {{x: {{plus: {{A: {rows}, b: [{', '.join(['0'] * 300)}]}}}}}}}}}}}}\n"
    out.append(spec_case("limits", "300 modes x horizon 1000",
                         matrix.replace("horizon: 3", "horizon: 1000"), command="validate"))
    names = "".join(f"  x{i}: {{bounds: [0, 1]}}\n" for i in range(1001))
    out.append(spec_case("limits", "1001 states", MINIMAL.replace("  x: {bounds: [-2, 2]}\n", names)))
    for n in (1001, 5000):
        ell = ", ".join(["{center: [0, 0], Q: [[1, 0], [0, 1]]}"] * n)
        out.append(spec_case("limits", f"{n} ellipsoids",
                             MINIMAL + f"hybrid: {{constraints: {{E: {{ellipsoids: [{ell}]}}}}}}\n"))
    for opt in ("starts: 0", "starts: 1001", "target: qp", "model: nope", "constraints: [nope]", "options: {a: 1}",
                "solver: 1", "bogus: 1"):
        out.append(spec_case("limits", f"controller {opt}", base.replace("C: {model: exact, target: milp}",
                                                                       "C: {model: exact, target: milp, " + opt + "}")
                             if not opt.startswith(("model", "target")) else
                             base.replace("C: {model: exact, target: milp}", "C: {" + opt + "}")))
    return out


def option_cases() -> list[Case]:
    spec = {"s.yaml": MINIMAL + MODEL}
    s = "{dir}/s.yaml"
    argvs = []
    for cmd, c in (("simulate", "C"), ("simulate", "NL")):
        for flag, values in (("--time-limit", ("nan", "inf", "-inf", "-1", "x", "1e400")),
                             ("--horizon", ("0", "-1", "1001", "100000", "nan", "1.5")),
                             ("--steps", ("0", "-2", "x", "1e3")), ("--mip-gap", ("nan", "-0.1", "2")),
                             ("--budget", ("0", "nan", "-1")), ("--mu", ("nan", "inf", "0", "-1", "3"))):
            for v in values:
                argvs.append([cmd, s, "-c", c, flag, v, "--out", "{dir}/out"])
    argvs += [["simulate", s, "-c", "NL", "--mip-gap", "0.1", "--out", "{dir}/out"],
              ["simulate", s, "-c", "NL", "--solver", "highs", "--out", "{dir}/out"],
              ["simulate", s, "-c", "NL", "--budget", "0.05", "--out", "{dir}/out"],
              ["simulate", s, "-c", "C", "--jit", "--out", "{dir}/out"],
              ["simulate", s, "-c", "nope", "--out", "{dir}/out"],
              ["simulate", s, "-c", "C", "--maneuver", "3", "--out", "{dir}/out"],
              ["simulate", s, "-c", "C", "--out", "{dir}/s.yaml"],
              ["simulate", s, "-c", "C", "--out", "/proc/version"],
              ["simulate", s, "-c", "C", "--out", "/dev/null/x"],
              ["simulate", s, "-c", "C", "--out", ""]]
    for v in (["9"], ["-3"], ["nan"], ["inf"], ["x=9"], ["x=nan"], ["y=1"], ["1", "2"], ["x"], ["x=1", "2"]):
        argvs.append(["solve", s, "--x0", *v])
    for flag, v in (("--time-limit", "nan"), ("--time-limit", "-1"), ("--mip-gap", "5"), ("--threads", "0"),
                    ("--horizon", "100000"), ("--horizon", "0"), ("--solver", "gurobi"), ("--target", "qp")):
        argvs.append(["solve", s, flag, v])
    argvs.append(["solve", s, "--target", "nlp", "--mip-gap", "0.1"])
    for v in ("nan", "inf", "0", "-1"):
        argvs.append(["compile", s, "--target", "nlp", "--temperature", v])
    argvs += [["compile", s, "--temperature", "0.1"], ["compile", s, "--target", "nlp", "--encoding", "log"],
              ["compile", s, "-o", "{dir}/missing/m.mps"], ["compile", s, "-o", "{dir}/m.txt"],
              ["compile", s, "-o", "{dir}"], ["compile", s, "--target", "nlp", "-o", "{dir}/m.lp"],
              ["compile", s, "--controller", "nope"], ["compile", "{dir}/none.yaml"], ["compile", "{dir}"]]
    for v in ("not an address", "tcp://", "tcp://host", "tcp://host:99999", "tcp://host:x", "http://host:1",
              "://x:1", "host:", "local:", "tcp://h:0"):
        argvs.append(["bench", "--scheduler", v, "--dry-run", "--out", "{dir}/out"])
    for flag, v in (("--workers", "0"), ("--workers", "-1"), ("--steps", "0"), ("--time-limit", "nan"),
                    ("--time-limit", "0"), ("--horizons", "0"), ("--horizons", "5000"), ("--scenario", "nope"),
                    ("--scenarios-file", "{dir}/none.yaml"), ("--maneuvers", "99")):
        argvs.append(["bench", flag, v, "--dry-run", "--out", "{dir}/out"])
    argvs += [["report", "{dir}"], ["report", "{dir}/none"], ["report", "{dir}/s.yaml"], ["demo", "{dir}/none.yaml"],
              ["demo", s, "--steps", "0"], ["validate", "{dir}/none.yaml"], ["validate", "{dir}"],
              ["validate", "/dev/zero"], ["fit", s, "--model", "Q"], ["maneuvers", s]]
    return [Case("options", " ".join(a[:1] + a[2:])[:60], a, dict(spec)) for a in argvs]


def store_cases() -> list[Case]:
    out = []
    for name, data in (("junk store", b"not a database" * 100), ("empty store", b""),
                       ("truncated store", b"SQLite format 3\x00" + b"\x00" * 50)):
        out.append(Case("store", name, ["report", "{dir}/o"], {"o/results.sqlite": data}))
    return out


def name_cases() -> list[Case]:
    out = []
    for n in ("../../escaped", "/etc/cron.d/x", "..", ".", "a/../../b", "x" * 300, "nul\0here", "sp ace",
              "ünïcödé", "-rf", ".hidden", "~root", "$(touch pwned)", "`id`", "a\nb", "con", "x/" * 50):
        text = (MINIMAL + MODEL).replace("name: tiny", f"name: {json.dumps(n)}")
        out.append(Case("names", f"spec name {n[:30]!r}", ["simulate", "{dir}/s.yaml", "-c", "C", "--out", "{dir}/out",
                                                          "--no-progress"], {"s.yaml": text}, expect="contain"))
        label = (MINIMAL + MODEL).replace("  C: {model: exact", f"  {json.dumps(n)}: {{model: exact")
        out.append(Case("names", f"label {n[:30]!r}", ["simulate", "{dir}/s.yaml", "-c", n, "--out", "{dir}/out",
                                                       "--no-progress"],
                        {"s.yaml": label}, expect="contain"))
    return out


def bigm_cases() -> list[Case]:
    bm = (ROOT / "examples" / "bemporad_morari.yaml").read_text()
    out = []
    for eps in ("1e-6", "1e-8", "1e-9", "1e-10", "1e-12"):
        text = bm.replace("eps: 0.01 ", f"eps: {eps} ")
        for argv in (["compile"], ["solve"], ["demo"], ["simulate", "-c", "MMPS-box", "--out", "{dir}/out"]):
            out.append(Case("big-M", f"eps {eps} {argv[0]}", [argv[0], "{dir}/s.yaml", *argv[1:]], {"s.yaml": text}))
    return out


def all_cases() -> list[Case]:
    return (yaml_cases() + expression_cases() + csv_cases() + reference_cases() + limit_cases() + option_cases()
            + store_cases() + name_cases() + bigm_cases())


# --- running ---------------------------------------------------------------------------------------
def materialize(case: Case, root: Path) -> Path:
    folder = root / "spec"
    folder.mkdir(parents=True)
    for rel, data in case.files.items():
        path = (folder / rel).resolve()
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(data, bytes):
            path.write_bytes(data)
        else:
            path.write_text(data)
    for rel, target in case.links.items():
        (folder / rel).symlink_to(target.replace("{dir}", str(folder)))
    return folder


def snapshot(root: Path) -> set[Path]:
    return {p for p in root.rglob("*") if p.is_file() or p.is_symlink()}


def judge(case: Case, code: int, err: str, out: str, new: set[Path], folder: Path) -> str | None:
    """Why the outcome is not clean, or None."""
    if "Traceback" in err or "Traceback" in out:
        return "traceback"
    if MARKER in err or MARKER in out:
        return "marker leaked"
    if case.expect == "contain":  # a run that writes only inside --out, or a clean refusal
        outside = [p for p in new if folder / "out" not in p.parents]
        if outside:
            return f"wrote outside --out: {outside[:3]}"
        if code == 0:
            return None
    if code != 2:
        return f"exit {code} (expected 2): {err.strip()[:200]}"
    lines = err.splitlines()
    if len(lines) != 1 or not lines[0].startswith("mmps") or ": error: " not in lines[0]:
        return f"not one error line: {err[:200]!r}"
    return None


def run_forked(argv: list[str], cwd: Path, as_limit: int) -> tuple[int, float, float, float, str, str]:
    """Run ``mmps.cli.main(argv)`` in a forked child: exit code, wall s, CPU s, peak RSS MB, stdout, stderr."""
    out_path, err_path = cwd / ".stdout", cwd / ".stderr"
    t0 = time.perf_counter()
    pid = os.fork()
    if pid == 0:  # the child: the real CLI entry point, guarded by resource limits
        code = 70
        try:
            os.chdir(cwd)
            resource.setrlimit(resource.RLIMIT_AS, (as_limit, as_limit))
            resource.setrlimit(resource.RLIMIT_CPU, (10, 10))
            fo = os.open(out_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
            fe = os.open(err_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
            os.dup2(fo, 1)
            os.dup2(fe, 2)
            from mmps.cli import main

            code = main(argv)
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else 2
        except BaseException:  # noqa: BLE001 - reported as the traceback it is
            import traceback

            traceback.print_exc()
            code = 70
        finally:
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(code)
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - t0
    code = os.waitstatus_to_exitcode(status)
    cpu = usage.ru_utime + usage.ru_stime
    return code, wall, cpu, usage.ru_maxrss / 1024, out_path.read_text(errors="replace"), \
        err_path.read_text(errors="replace")


def run_cold(argv: list[str], cwd: Path) -> tuple[int, float, str, str]:
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "mmps", *argv], cwd=cwd, capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120, errors="replace")
    return p.returncode, time.perf_counter() - t0, p.stdout, p.stderr


def vm_size() -> int:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmSize:"):
            return int(line.split()[1]) * 1024
    return 4 << 30


def rss_mb() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return 0.0


def input_battery(quick: bool, cold_sample: int) -> dict:
    os.environ["MMPS_HOSTILE_SECRET"] = MARKER  # /proc/self/environ holds it
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    sys.path.insert(0, str(ROOT))
    import mmps.cli  # noqa: F401 - warm parent: the children fork from here
    from mmps.cli import build_parser

    build_parser()  # every subcommand module imported once
    # what the commands import lazily: measured cases then cost the refusal, not the imports (the cold
    # sample below includes them)
    import matplotlib
    import scipy.optimize  # noqa: F401

    import mmps.bench.report  # noqa: F401
    import mmps.bench.sweep  # noqa: F401
    import mmps.encode.compile  # noqa: F401
    import mmps.mpc.factory  # noqa: F401
    import mmps.mpc.loop  # noqa: F401
    import mmps.solvers  # noqa: F401
    import mmps.system  # noqa: F401

    matplotlib.use("Agg")
    cases = all_cases()
    if quick:
        cases = cases[::4]
    base_rss = rss_mb()
    limit = vm_size() + 400 * 1024 * 1024
    results = []
    with tempfile.TemporaryDirectory(prefix="mmps-hostile-") as tmp:
        tmp = Path(tmp)
        for i, case in enumerate(cases):
            root = tmp / f"c{i}"
            folder = materialize(case, root)
            argv = [a.replace("{dir}", str(folder)) for a in case.argv]
            before = snapshot(tmp)
            code, wall, cpu, rss, out, err = run_forked(argv, folder, limit)
            new = snapshot(tmp) - before - {folder / ".stdout", folder / ".stderr"}
            why = judge(case, code, err, out, new, folder)
            extra = rss - base_rss
            # the budget is for refusals; a 'contain' case is a whole (short) run, reported apart
            over = [w for w, bad in (("wall", wall > WALL_BUDGET), ("memory", extra > MEMORY_BUDGET_MB)) if bad] \
                if case.expect == "refuse" else []
            results.append({"class": case.cls, "case": case.name, "argv": argv[:1], "exit": code, "wall": wall,
                            "cpu": cpu, "rss_extra_mb": extra, "problem": why, "over": over,
                            "message": err.strip().splitlines()[-1][:300] if err.strip() else ""})
            shutil.rmtree(root, ignore_errors=True)
        cold = []
        step = max(1, len(cases) // cold_sample) if cold_sample else 0
        for i, case in enumerate(cases[::step] if step else []):
            root = tmp / f"cold{i}"
            folder = materialize(case, root)
            argv = [a.replace("{dir}", str(folder)) for a in case.argv]
            code, wall, out, err = run_cold(argv, folder)
            forked = next(r for r in results if r["case"] == case.name and r["class"] == case.cls)
            cold.append({"case": case.name, "exit": code, "wall": wall, "same_exit": code == forked["exit"],
                         "problem": judge(case, code, err, out, set(), folder)})
            shutil.rmtree(root, ignore_errors=True)
    return {"cases": results, "cold": cold, "parent_rss_mb": base_rss}


# --- sweep fault battery ---------------------------------------------------------------------------
RUN_MODULE = '''
import os, signal, time
from pathlib import Path

def fault_run(config):
    log = os.environ["MMPS_FAULT_LOG"]
    key = f"{config['controller']}-{config['maneuver']}-{config['horizon']}"
    with open(log, "a") as fh:
        fh.write(f"start {os.environ.get('MMPS_FAULT_PHASE')} {key}\\n")
    flag = os.environ.get("MMPS_FAULT_KILL_FLAG")
    if flag and key == os.environ.get("MMPS_FAULT_KILL_KEY") and not Path(flag).exists():
        Path(flag).write_text("x")
        os.kill(os.getpid(), signal.SIGKILL)
    time.sleep(0.15)
    with open(log, "a") as fh:
        fh.write(f"end {os.environ.get('MMPS_FAULT_PHASE')} {key}\\n")
    return {"metrics": {"error_mean": 1.0, "error_max": 2.0, "time_mean": 0.1}, "series": {}}
'''

DRIVER = '''
import os, sys
sys.path.insert(0, {helper!r})
from faultrun import fault_run
from mmps.bench.scenarios import RunConfig
from mmps.bench.store import Store, StoreError
from mmps.bench.sweep import open_executor, run_sweep
runs = [RunConfig("ideal", "spec", "C", 1 + i % 5, 5 + i, steps=10) for i in range({n})]
try:
    with Store({out!r}) as st:
        if {full}:
            st._db.execute("PRAGMA max_page_count = " + str(st._db.execute("PRAGMA page_count").fetchone()[0] + 1))
        with open_executor(workers=2) as ex:
            s = run_sweep(runs, st, fault_run, code_version="v", spec_hashes={{"spec": "h"}}, executor=ex,
                          progress=False)
    print(f"ok={{s.ok}} lost={{s.lost}} skipped={{s.skipped}}")
except StoreError as exc:
    print(f"store error: {{exc}}", file=sys.stderr)
    sys.exit(2)
except KeyboardInterrupt:
    sys.exit(130)
'''


def sweep_battery(n: int = 40) -> dict:
    """Each fault on a fresh store of ``n`` toy runs, then a resume; see the module docstring."""
    from mmps.bench.store import Store

    faults = [("kill a worker", "kill-worker"), ("SIGTERM the driver", "sigterm"), ("SIGKILL the driver", "sigkill"),
              ("full store", "full"), ("second sweep while one runs", "concurrent")]
    report = {"phases": [], "lost": 0, "duplicated": 0, "left": 0, "final_stored": 0, "expected": 0,
              "executions": 0}
    with tempfile.TemporaryDirectory(prefix="mmps-faults-") as tmp:
        tmp = Path(tmp)
        (tmp / "faultrun.py").write_text(textwrap.dedent(RUN_MODULE))
        for f, (title, fault) in enumerate(faults):
            out, log = tmp / f"store{f}", tmp / f"runs{f}.log"
            env = {**os.environ, "PYTHONPATH": str(ROOT), "MMPS_FAULT_LOG": str(log)}

            def stored(out=out) -> dict[str, str]:
                if not (out / "results.sqlite").exists():
                    return {}
                with Store(out, readonly=True) as st:
                    return {f"{r.config.controller}-{r.config.maneuver}-{r.config.horizon}": r.finished_at
                            for r in st.rows()}

            def start(phase: str, full: bool = False, extra_env: dict | None = None, out=out, env=env):
                script = textwrap.dedent(DRIVER.format(helper=str(tmp), out=str(out), n=n, full=full))
                return subprocess.Popen([sys.executable, "-c", script], start_new_session=True, text=True,
                                        env={**env, "MMPS_FAULT_PHASE": phase, **(extra_env or {})},
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE)

            def wait_rows(proc, at_least: int, stored=stored, timeout: float = 120) -> None:
                deadline = time.monotonic() + timeout
                while time.monotonic() < deadline and proc.poll() is None:
                    try:
                        if len(stored()) >= at_least:
                            return
                    except Exception:  # noqa: BLE001 - the driver is still creating the store
                        pass
                    time.sleep(0.02)

            for step, phase_fault in ((0, fault), (1, "none")):
                if fault == "kill-worker" and step == 1:
                    break  # the fault itself must end with every run stored
                phase = f"f{f}s{step}"
                before = stored()
                extra = {}
                if phase_fault == "kill-worker":
                    extra = {"MMPS_FAULT_KILL_FLAG": str(tmp / "killed"), "MMPS_FAULT_KILL_KEY": "C-3-7"}
                proc = start(phase, full=phase_fault == "full", extra_env=extra)
                note = ""
                if phase_fault in ("sigterm", "sigkill"):
                    wait_rows(proc, 3)
                    with contextlib_suppress():
                        os.kill(proc.pid, signal.SIGTERM if phase_fault == "sigterm" else signal.SIGKILL)
                if phase_fault == "concurrent":
                    wait_rows(proc, 1)
                    second = start(phase + "b")
                    _, e2 = second.communicate(timeout=120)
                    note = f"second sweep: exit {second.returncode}: {e2.strip()[-150:]}"
                try:
                    o, e = proc.communicate(timeout=300)
                except subprocess.TimeoutExpired:
                    os.killpg(proc.pid, signal.SIGKILL)
                    o, e = proc.communicate()
                leftovers = []
                for _ in range(40):  # up to 2 s for processes to finish exiting
                    leftovers = [pid for pid in _pids() if _pgid(pid) == proc.pid and not _zombie(pid)]
                    if not leftovers:
                        break
                    time.sleep(0.05)
                left = len(leftovers)
                if leftovers:
                    note = (note + " left: " + "; ".join(_cmdline(p)[:60] for p in leftovers)).strip()
                with contextlib_suppress():
                    os.killpg(proc.pid, signal.SIGKILL)  # clean up whatever was counted
                after = stored()
                lost = [k for k in before if after.get(k) != before[k]]
                lines = log.read_text().splitlines() if log.exists() else []
                ran = {ln.split()[2] for ln in lines if ln.split()[1] in (phase, phase + "b")}
                dup = sorted(k for k in ran if k in before)
                ends = sum(1 for ln in lines if ln.startswith("end ") and ln.split()[1] in (phase, phase + "b"))
                report["lost"] += len(lost)
                report["duplicated"] += len(dup)
                report["left"] += left
                report["phases"].append({"phase": title if step == 0 else "  resume", "exit": proc.returncode,
                                         "stored_before": len(before), "stored_after": len(after),
                                         "lost": len(lost), "duplicated": len(dup), "left": left, "ends": ends,
                                         "out": (o or "").strip()[-120:], "err": (e or "").strip()[-200:],
                                         "note": note})
            final = stored()
            report["final_stored"] += len(final)
            report["expected"] += n
            report["executions"] += sum(ln.startswith("end ") for ln in
                                        (log.read_text().splitlines() if log.exists() else []))
    return report


def _zombie(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] in ("Z", "X")
    except OSError:
        return True


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return "?"


def _pids() -> list[int]:
    return [int(p.name) for p in Path("/proc").iterdir() if p.name.isdigit()]


def _pgid(pid: int) -> int | None:
    try:
        return os.getpgid(pid)
    except (ProcessLookupError, PermissionError):
        return None


class contextlib_suppress:  # noqa: N801 - a tiny suppress(ProcessLookupError)
    def __enter__(self):
        return self

    def __exit__(self, kind, value, tb):
        return kind is ProcessLookupError


# --- report ----------------------------------------------------------------------------------------
def summarize(inputs: dict, sweep: dict) -> str:
    cases = inputs["cases"]
    if not cases:
        return summarize_sweep(sweep)
    lines = ["input battery (each case in its own forked process running mmps.cli.main):", ""]
    lines.append(f"{'class':14} {'cases':>6} {'clean':>6} {'wall max':>9} {'wall p95':>9} {'cpu max':>8} "
                 f"{'+MB max':>8} {'over':>5}")
    by: dict[str, list] = {}
    for r in cases:
        by.setdefault(r["class"], []).append(r)
    for cls, rs in [*by.items(), ("all", cases)]:
        walls = sorted(r["wall"] for r in rs)
        p95 = walls[min(len(walls) - 1, int(0.95 * len(walls)))]
        lines.append(f"{cls:14} {len(rs):6d} {sum(r['problem'] is None for r in rs):6d} {walls[-1]:9.3f} {p95:9.3f} "
                     f"{max(r['cpu'] for r in rs):8.3f} {max(r['rss_extra_mb'] for r in rs):8.1f} "
                     f"{sum(bool(r['over']) for r in rs):5d}")
    lines.append("")
    lines.append(f"parent (warm, mmps imported) RSS {inputs['parent_rss_mb']:.0f} MB; budget {WALL_BUDGET:g} s wall, "
                 f"{MEMORY_BUDGET_MB:g} MB above the parent")
    bad = [r for r in cases if r["problem"] or r["over"]]
    for r in bad[:40]:
        lines.append(f"  NOT CLEAN {r['class']}/{r['case']}: {r['problem'] or ''} {r['over'] or ''} "
                     f"(wall {r['wall']:.2f} s) {r['message'][:120]}")
    tb = sum(r["problem"] == "traceback" for r in cases)
    lines.append(f"tracebacks: {tb}; markers leaked: {sum(r['problem'] == 'marker leaked' for r in cases)}")
    if inputs["cold"]:
        cold = inputs["cold"]
        lines.append(f"cold sample (python -m mmps, new interpreter): {len(cold)} cases, "
                     f"{sum(c['problem'] is None for c in cold)} clean, {sum(c['same_exit'] for c in cold)} same exit "
                     f"code as forked, wall {min(c['wall'] for c in cold):.2f}..{max(c['wall'] for c in cold):.2f} s")
    return "\n".join(lines) + "\n\n" + summarize_sweep(sweep)


def summarize_sweep(sweep: dict) -> str:
    lines = ["sweep fault battery (each fault on a fresh store of 40 toy runs, 2 workers, then a resume):", ""]
    lines.append(f"{'phase':30} {'exit':>5} {'before':>7} {'after':>6} {'runs done':>9} {'lost':>5} {'dup':>4} "
                 f"{'left':>5}")
    for p in sweep["phases"]:
        lines.append(f"{p['phase']:30} {p['exit']:5d} {p['stored_before']:7d} {p['stored_after']:6d} {p['ends']:9d} "
                     f"{p['lost']:5d} {p['duplicated']:4d} {p['left']:5d}  {p['note'][:80]}")
    lines.append(f"total: {sweep['lost']} completed runs lost, {sweep['duplicated']} stored runs executed again, "
                 f"{sweep['left']} processes left; {sweep['final_stored']}/{sweep['expected']} stored at the end, "
                 f"{sweep['executions']} completed executions")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="every 4th input case")
    ap.add_argument("--cold", type=int, default=20, help="cases also run in a new interpreter (default 20)")
    ap.add_argument("--no-sweep", action="store_true", help="skip the sweep fault battery")
    ap.add_argument("--no-inputs", action="store_true", help="skip the input battery")
    ap.add_argument("--json", type=Path, help="write every case here")
    args = ap.parse_args()
    inputs = input_battery(args.quick, args.cold) if not args.no_inputs else {"cases": [], "cold": [],
                                                                             "parent_rss_mb": 0.0}
    if args.json:
        args.json.write_text(json.dumps({"inputs": inputs}, indent=1))
    sweep = sweep_battery() if not args.no_sweep else {"phases": [], "lost": 0, "duplicated": 0, "left": 0,
                                                       "final_stored": 0, "expected": 0, "executions": 0}
    print(summarize(inputs, sweep))
    if args.json:
        args.json.write_text(json.dumps({"inputs": inputs, "sweep": sweep}, indent=1))
    clean = all(r["problem"] is None and not r["over"] for r in inputs["cases"])
    return 0 if clean and sweep["lost"] == 0 and sweep["duplicated"] == 0 and sweep["left"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
