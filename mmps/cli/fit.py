"""``mmps fit SPEC``: hybridize a spec's nonlinear problem.

``--model R|S|T`` fits the MMPS prediction model on that sampling grid (one Kripfganz form per state,
fitted on the increment ``F_s(z) - x_s``); ``--constraints RMP|BMP|REL|BEL`` fits the constraint
approximation. Each is written as YAML (``model-<grid>.yaml`` / ``constraint-<kind>.yaml`` in
``--out``, default ``fitted/`` next to the spec) that the spec references with ``file:``, and a report
is printed: one-step errors per state normalized by the state's range (held-out T grid and the
maneuvers), or coverage / false feasible (region, box and near-boundary points, maneuvers).
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace
from pathlib import Path

from mmps.cli.common import add_mpc_term_arguments, output_dir
from mmps.errors import MmpsError


def register(subparsers) -> None:
    p = subparsers.add_parser("fit", help="fit hybrid models (R, S, T) and constraint approximations (RMP, BMP, "
                              "REL, BEL)", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("spec", help="the spec (e.g. specs/vehicle.yaml)")
    p.add_argument("--model", action="append", default=[], metavar="GRID",
                   help="R, S or T (repeatable, or comma-separated, or 'all' for these three), or C: around the "
                   "closed loops of --anchors")
    p.add_argument("--name", default=None, help="name of the fitted model or constraint approximation (its file "
                   "model-NAME.yaml or constraint-NAME.yaml); default: the grid's letter or the kind (one --model or "
                   "one --constraints only)")
    p.add_argument("--anchors", default="NL-1,T-BMP", metavar="CTRL,..",
                   help="grid C: controllers whose closed loops (every maneuver, the plant frictions of --anchor-mu) "
                   "give the anchors (default %(default)s; MILP ones with the default preset, no budget)")
    p.add_argument("--anchor-mu", default="none,0.7", help="grid C: plant frictions of the anchor loops (default "
                   "%(default)s)")
    p.add_argument("--anchor-maneuvers", default=None, help="grid C: maneuvers of the anchor loops (default: all)")
    p.add_argument("--anchors-file", default=None, metavar="CSV",
                   help="grid C: read the anchor rows (x, u) from this CSV (a header of the states and inputs) "
                   "instead of running the anchor loops: the fit then does not move with those controllers")
    p.add_argument("--save-anchors", default=None, metavar="CSV", help="grid C: write the anchor rows used here")
    p.add_argument("--closed-loop-noise", default="0.03,0.3", metavar="X,U",
                   help="grid C: state noise (state ranges) and input spread (input half-ranges) around the anchors "
                   "(default %(default)s)")
    p.add_argument("--closed-loop-share", type=float, default=0.5,
                   help="grid C: share of closed-loop samples, the rest from the T grid (default 0.5)")
    p.add_argument("--multistep", type=int, default=0, metavar="H",
                   help="after the one-step fit, fine-tune the model on its rollout error over H steps (the MPC "
                   "horizon) along segments around the anchors (grid C) or the training grid (default 0: off)")
    p.add_argument("--multistep-segments", type=int, default=4000, metavar="N",
                   help="--multistep: training segments (and as many held out), before mirroring (default 4000)")
    p.add_argument("--multistep-keep-zeros", action="store_true",
                   help="--multistep: keep the one-step fit's zero coefficients (zero pieces, variables a piece "
                   "leaves out) zero, so the tuned model keeps its sparsity")
    p.add_argument("--bands", default=None, metavar="STATE=E1,E2,..",
                   help="fit a family of models by operating region instead of one: a member per band of STATE "
                   "between the edges (e.g. vx=27,37: three members), files model-NAME1.yaml .. (one --model)")
    p.add_argument("--band-margin", type=float, default=None, metavar="M",
                   help="--bands: each member's samples span its band widened by M on both sides, so neighbours "
                   "overlap (default 2, in the state's units)")
    p.add_argument("--constraints", action="append", default=[], metavar="KIND",
                   help="RMP, BMP, REL or BEL (repeatable, or comma-separated, or 'all')")
    p.add_argument("--out", default=None, help="output directory (default: fitted/ next to the spec)")
    p.add_argument("--samples", type=int, default=20000, help="training samples per model fit (default 20000)")
    p.add_argument("--constraint-samples", type=int, default=8000,
                   help="region (and as many boundary and near-boundary) samples per constraint fit (default 8000)")
    p.add_argument("--test-samples", type=int, default=4000, help="held-out samples for the report (default 4000)")
    p.add_argument("--seed", type=int, default=0, help="seed of every grid and fit (default 0)")
    p.add_argument("--restarts", type=int, default=20, help="restarts of the models' MMPS regression (default 20)")
    p.add_argument("--modes", default=None, metavar="S=P+M,...",
                   help="mode counts per state P+ + P-, e.g. 'vx=1+1,vy=2+1' (default vx=1+1,vy=1+1,r=2+2; "
                   "docs/hybridization.md says why)")
    p.add_argument("--constraint-modes", default=None, metavar="K=..,...",
                   help="e.g. 'RMP=2+1,BMP=4+2,REL=2,BEL=2' (MMPS: R+ + R-; ellipsoids: n_e; default "
                   "RMP=2+1,BMP=2+1,REL=2,BEL=2)")
    p.add_argument("--domain", default="auto",
                   help="operating domain of the trajectory grids and constraint samples, 'OUTPUT<=LIMIT' with a "
                   "state-only output of the spec, or 'none' (default auto: beta_r<=1.5 if the spec has beta_r)")
    p.add_argument("--mirror", default=None, metavar="VARS",
                   help="variables negated by a symmetry of the model, used to mirror the samples (default: vy,r,delta "
                   "when the spec has them), or 'none'")
    p.add_argument("--constraint-function", default="G", help="the spec constraint to approximate (default G)")
    p.add_argument("--ff-target", type=float, default=0.05, help="false-feasible budget of the calibration")
    p.add_argument("--sweep", action="store_true", help="with --model: report accuracy against mode count instead")
    p.add_argument("--plot", metavar="DIR", default=None, help="write figures into DIR")
    p.add_argument("--json", action="store_true", help="print the reports as JSON")
    from mmps.cli.simulate import stage_option

    d = p.add_argument_group("error budget (--diagnose, mmps.bench.budget; docs/hybridization.md)")
    d.add_argument("--diagnose", default=None, metavar="CTRL,..",
                   help="instead of fitting: the error budget of these controllers along their closed loops "
                   "(floor + constraint + model = measured tracking error; prediction errors; conservatism)")
    d.add_argument("--maneuver", default="1,2,3,4,5", help="maneuvers of --diagnose (default 1,2,3,4,5)")
    d.add_argument("--mu", default="none", help="plant frictions of --diagnose, comma-separated, 'none' = the "
                   "spec's mu0 (default none)")
    d.add_argument("--horizon", type=int, default=None, help="Np of --diagnose (default: the spec's)")
    d.add_argument("--steps", type=int, default=None, help="closed-loop steps of --diagnose (default: the spec's)")
    d.add_argument("--stage", action="append", type=stage_option, default=[], metavar="KEY=VALUE",
                   help="--diagnose: a stage option of the diagnosed hybrid controllers (docs/controller.md), e.g. "
                   "offset=true, offset_gain=0.25; repeatable")
    d.add_argument("--plant", default="nonlinear",
                   help="plant of --diagnose: 'nonlinear', 'high-fidelity' (the plant beside the spec, tracking its "
                   "own references) or a hybrid model name (an exact MMPS plant)")
    add_mpc_term_arguments(d, "every run of --diagnose")
    p.set_defaults(run=run)


def _names(values: list[str], allowed: tuple[str, ...], what: str, extra: tuple[str, ...] = ()) -> list[str]:
    """The names in ``values``; ``all`` means every name of ``allowed`` (not the ``extra`` ones)."""
    out: list[str] = []
    for v in values:
        for name in v.split(","):
            name = name.strip()
            if not name:
                continue
            if name.lower() == "all":
                out.extend(allowed)
            elif name.upper() in allowed + extra:
                out.append(name.upper())
            else:
                raise MmpsError(f"--{what}: unknown {name!r}; choose from {', '.join(allowed + extra)} or 'all'")
    return list(dict.fromkeys(out))


def _pairs(text: str | None, option: str) -> dict:
    out: dict = {}
    if not text:
        return out
    for item in text.split(","):
        key, sep, value = item.partition("=")
        try:
            if not sep:
                raise ValueError
            parts = [int(x) for x in value.split("+")]
            if len(parts) > 2 or min(parts) < 1:
                raise ValueError
        except ValueError:
            raise MmpsError(f"{option}: expected NAME=P+M (or NAME=N for ellipsoids) with counts >= 1, "
                            f"got {item!r}") from None
        out[key.strip()] = tuple(parts) if len(parts) == 2 else parts[0]
    return out


def _bands(args, grids: list[str]) -> tuple[str, list[float]] | None:
    """``--bands STATE=E1,E2,..``: the selector and its edges (checked against the box by the fit)."""
    if args.bands is None:
        if args.band_margin is not None:
            raise MmpsError("--band-margin needs --bands")
        return None
    state, sep, edges = args.bands.partition("=")
    if not sep or not state.strip() or not edges.strip():
        raise MmpsError(f"--bands: expected STATE=E1,E2,.. (e.g. vx=27,37), got {args.bands!r}")
    if len(grids) != 1:
        raise MmpsError("--bands fits one model family: give exactly one --model")
    values = _numbers(edges, "--bands", float)
    if any(e is None for e in values):
        raise MmpsError(f"--bands: expected numbers, got {args.bands!r}")
    return state.strip(), values


def _mirror(text: str | None) -> tuple[str, ...] | None:
    if text is None:
        return None
    if text.strip().lower() == "none":
        return ()
    return tuple(n.strip() for n in text.split(",") if n.strip())


def run(args: argparse.Namespace) -> int:
    if args.diagnose:
        return _diagnose(args)
    ctx, grids, kinds, bands, out = context(args)
    if args.sweep:
        return _sweep(ctx, grids or ["T"], args)
    reports = {}
    if bands is not None:
        reports[f"family-{args.name or grids[0]}"] = _fit_family(ctx, grids[0], *bands, out, args)
    for g in grids if bands is None else []:
        reports[f"model-{g}"] = _fit_model(ctx, g, out, args)
    for k in kinds:
        reports[f"constraint-{args.name or k}"] = _fit_constraint(ctx, k, out, args)
    if args.json:
        print(json.dumps(reports, indent=2))
    return 0


def context(args: argparse.Namespace):
    """The checked options of a fit: ``(FitContext, grids, constraint kinds, bands or None, output dir)``
    (grid C's anchor loops are run here)."""
    from mmps.fit.pipeline import ANCHORED_GRIDS, CONSTRAINTS, GRIDS, FitSettings

    grids = _names(args.model, GRIDS, "model", extra=ANCHORED_GRIDS)
    kinds = _names(args.constraints, CONSTRAINTS, "constraints")
    if not grids and not kinds:
        raise MmpsError("nothing to fit: give --model R|S|T and/or --constraints RMP|BMP|REL|BEL")
    if min(args.samples, args.constraint_samples, args.test_samples) < 50:
        raise MmpsError("--samples, --constraint-samples and --test-samples must be at least 50, got "
                        f"{args.samples}, {args.constraint_samples}, {args.test_samples}")
    if args.multistep < 0 or args.multistep_segments < 50:
        raise MmpsError(f"--multistep must be >= 0 and --multistep-segments >= 50, got {args.multistep}, "
                        f"{args.multistep_segments}")
    if args.restarts < 1:
        raise MmpsError(f"--restarts must be at least 1, got {args.restarts}")
    modes = _pairs(args.modes, "--modes")
    if any(not isinstance(v, tuple) for v in modes.values()):
        raise MmpsError("--modes: give each state as NAME=P+M, e.g. vx=1+1")
    settings = FitSettings(samples=args.samples, constraint_samples=args.constraint_samples,
                           test_samples=args.test_samples, seed=args.seed,
                           restarts=args.restarts, modes=modes, ff_target=args.ff_target,
                           domain=None if args.domain.lower() == "none" else args.domain,
                           constraint=args.constraint_function, mirror=_mirror(args.mirror),
                           closed_loop_share=args.closed_loop_share, multistep=args.multistep,
                           multistep_segments=args.multistep_segments,
                           multistep_keep_zeros=args.multistep_keep_zeros)
    noise = _numbers(args.closed_loop_noise, "--closed-loop-noise", float)
    if len(noise) != 2 or any(v is None or v < 0 for v in noise):
        raise MmpsError(f"--closed-loop-noise: expected X,U (two numbers >= 0), got {args.closed_loop_noise!r}")
    settings.x_noise, settings.u_spread = noise
    if not 0 < args.closed_loop_share <= 1:
        raise MmpsError(f"--closed-loop-share must be in (0, 1], got {args.closed_loop_share}")
    if args.name is not None and (len(grids) + len(kinds) != 1 or
                                  not args.name.replace("-", "").replace("_", "").isalnum()):
        raise MmpsError("--name names one fitted object (give exactly one --model or one --constraints) and must be "
                        f"letters, digits, - or _, got {args.name!r}")
    bands = _bands(args, grids)
    settings.constraint_modes.update(_pairs(args.constraint_modes, "--constraint-modes"))
    for k in settings.constraint_modes:
        if k not in CONSTRAINTS:
            raise MmpsError(f"--constraint-modes: unknown {k!r}; choose from {', '.join(CONSTRAINTS)}")
    from mmps.fit.pipeline import FitContext, load_for_fit

    problem = load_for_fit(args.spec)
    unknown = [s for s in modes if s not in problem.state_names]
    if unknown:
        raise MmpsError(f"--modes: {unknown} are not states of {args.spec}; states are {problem.state_names}")
    out = output_dir(Path(args.out) if args.out else Path(args.spec).parent / "fitted")  # before minutes of fitting
    if args.plot:
        output_dir(args.plot, "--plot")
    anchors = None
    if any(g in ANCHORED_GRIDS for g in grids):
        from mmps.bench.anchors import anchor_digest, write_anchors

        anchors = _anchors(args, settings, problem)
        settings.anchor_digest = anchor_digest(anchors)
        if args.save_anchors:
            write_anchors(args.save_anchors, anchors, problem.state_names + problem.input_names)
    return FitContext(problem, settings, anchors=anchors), grids, kinds, bands, out


def _anchors(args, settings, fit_problem):
    """The closed-loop rows (x, u) grid C samples around: ``--anchors`` on every maneuver at ``--anchor-mu``,
    or the rows of ``--anchors-file``."""
    from mmps.bench.anchors import closed_loop_anchors, read_anchors
    from mmps.mpc.factory import controller_names, unknown
    from mmps.spec import load
    from mmps.system.maneuvers import MANEUVERS

    if args.anchors_file:
        anchors = read_anchors(args.anchors_file, fit_problem.state_names + fit_problem.input_names)
        settings.anchor_runs = f"file {Path(args.anchors_file).name} ({len(anchors)} rows)"
        return anchors

    problem = load(args.spec)
    names = [c.strip() for c in args.anchors.split(",") if c.strip()]
    for c in names:
        if c not in problem.controllers:
            raise unknown("controller", c, controller_names(problem))
    mus = _numbers(args.anchor_mu, "--anchor-mu", float)
    maneuvers = _numbers(args.anchor_maneuvers, "--anchor-maneuvers") if args.anchor_maneuvers else list(MANEUVERS)
    bad = [m for m in maneuvers if m not in MANEUVERS]
    if bad:
        raise MmpsError(f"--anchor-maneuvers: unknown maneuvers {bad} (valid: {', '.join(map(str, MANEUVERS))})")
    runs = [(c, m, mu) for c in names for mu in mus for m in maneuvers]
    settings.anchor_runs = f"{','.join(names)} on maneuvers {','.join(map(str, maneuvers))} at mu " + \
        ",".join("mu0" if mu is None else f"{mu:g}" for mu in mus)
    return closed_loop_anchors(args.spec, runs, problem=problem)


def _progress(total: int, desc: str):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, file=sys.stderr, leave=False, disable=not sys.stderr.isatty())


def _write(path: Path, data: dict, header: str) -> None:
    import yaml

    path.parent.mkdir(parents=True, exist_ok=True)
    text = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=1000)
    if path.exists():  # fitted files are regenerated by design: replaced, and said so
        print(f"mmps fit: replacing {path}", file=sys.stderr)
    path.write_text(f"# {header}\n{text}")


def _fit_model(ctx, grid: str, out: Path, args) -> dict:
    from mmps.fit.pipeline import fit_hybrid_model
    from mmps.fit.plots import plot_model
    from mmps.spec import dump_hybrid_model

    bar = _progress(len(ctx.states), f"model {grid}")
    model, report = fit_hybrid_model(ctx, grid, progress=lambda s: bar.update(1))
    bar.close()
    if args.name:
        model = replace(model, name=args.name)
    stem = f"model-{args.name or grid}"
    _save(stem, dump_hybrid_model(model), f"MMPS prediction model fitted on grid {grid}",
          report, _print_model, lambda path: plot_model(ctx, model, path), out, args)
    return report


def _fit_family(ctx, grid: str, select: str, edges: list[float], out: Path, args) -> dict:
    """The members of a family by bands of ``select``, each written as a model file, and the spec entry."""
    import os

    from mmps.fit.family import DEFAULT_MARGIN, fit_family
    from mmps.fit.plots import plot_model
    from mmps.spec import dump_hybrid_model

    name = args.name or grid
    margin = DEFAULT_MARGIN if args.band_margin is None else args.band_margin
    bar = _progress(len(ctx.states) * (len(edges) + 1), f"family {name}")
    members, report = fit_family(ctx, grid, select, edges, name, margin, progress=lambda s: bar.update(1))
    bar.close()
    paths = []
    for model, r in zip(members, report["members"], strict=True):
        (a, b), (wa, wb) = r["band"], r["window"]
        if not args.json:
            print(f"member {r['member']} of family {name}: {select} in [{a:g}, {b:g}), fitted on {wa:g}..{wb:g}")
        _save(f"model-{model.name}", dump_hybrid_model(model), f"member {r['member']} of the MMPS model family "
              f"{name} ({select} in [{a:g}, {b:g})) fitted on grid {grid}", r, _print_model,
              lambda path, m=model: plot_model(ctx, m, path), out, args)
        paths.append(os.path.relpath(out / f"model-{model.name}.yaml", Path(args.spec).resolve().parent))
    if not args.json:
        _print_family(report["family"], ctx.states)
        files = ", ".join(f"{{file: {p}}}" for p in paths)
        print(f"spec entry (hybrid: models:): {name}: {{family: {{select: {select}, bands: "
              f"[{', '.join(f'{e:g}' for e in edges)}], members: [{files}]}}}}")
    return report


def _print_family(f: dict, states: list[str]) -> None:
    if "maneuvers_all" not in f:
        return
    e = f["maneuvers_all"]
    print(f"family along the maneuvers (each row by its band's member; rows per member {f['rows_per_member']}), "
          "one-step RMSE / max % of range: " + ", ".join(f"{s} {e[s]['rmse_pct']:.3f} / {e[s]['max_pct']:.2f}"
                                                        for s in states))
    for key, what in (("multistep", "each window"), ("held_out", "held-out segments around the anchors, each")):
        ms = f.get(key)
        if ms:
            cells = ", ".join(f"{s} {ms['rmse_pct_j1'][s]:.3f} / {ms['rmse_pct_jH'][s]:.2f}" for s in states)
            print(f"  over H={ms['horizon']} ({what} by its first state's member, n={ms['n']}): "
                  f"loss {ms['loss']:.3g}; RMSE j=1 / j=H {cells}")


def _fit_constraint(ctx, kind: str, out: Path, args) -> dict:
    from mmps.fit.pipeline import fit_hybrid_constraint
    from mmps.fit.plots import plot_constraint
    from mmps.spec import dump_hybrid_constraint

    bar = _progress(1, f"constraint {kind}")
    c, report = fit_hybrid_constraint(ctx, kind)
    bar.update(1)
    bar.close()
    _save(f"constraint-{args.name or kind}", dump_hybrid_constraint(c), f"{kind} constraint approximation fitted",
          report, _print_constraint, lambda path: plot_constraint(ctx, c, path), out, args)
    return report


def _save(stem: str, data: dict, what: str, report: dict, printer, plot, out: Path, args) -> None:
    """Write ``OUT/stem.yaml`` (with the command that regenerates it), print the report, plot on request."""
    path = out / f"{stem}.yaml"
    _write(path, data, f"{what} by `{_command(args)}`")
    if not args.json:
        printer(report, path)
    if args.plot:
        plot(Path(args.plot) / f"{stem}.png")


def _command(args) -> str:
    """The command line that regenerates the file (``--plot`` and ``--json`` do not change it)."""
    argv, out, skip = sys.argv[2:], [], False
    for a in argv:
        if skip:
            skip = False
        elif a == "--plot":
            skip = True
        elif not a.startswith("--plot=") and a != "--json":
            out.append(a)
    return " ".join(["mmps fit", *out])


def _print_model(r: dict, path: Path) -> None:
    print(f"model {r['grid']}: {r['samples']} samples, {r['seconds']} s, modes "
          + ", ".join(f"{s} {p}+{m}" for s, (p, m) in r["modes"].items())
          + f" ({r['binaries_per_step']} binaries per step) -> {path}")
    print(f"  {'one-step error, % of range':<34}" + "".join(f"{s:>16}" for s in r["modes"]))
    rows = [("held-out T grid", r["held_out_T"])]
    if "maneuvers_all" in r:
        rows.append(("all maneuvers", r["maneuvers_all"]))
        rows += [(f"maneuver {n}", e) for n, e in r["maneuvers"].items()]
    for label, e in rows:
        cells = "".join(f"{e[s]['rmse_pct']:>8.3f} /{e[s]['max_pct']:>6.2f}" for s in r["modes"])
        print(f"  {label + ' (RMSE / max)':<34}{cells}")
    signs = r.get("gain_signs_wrong_pct", {})
    wrong = ", ".join(f"{s}/{u} {v:.1f}" for s, d in signs.items() for u, v in d.items() if v)
    if signs:
        print(f"  wrong-signed input gains, % of the held-out T grid: {wrong or 'none'}")
    ms = r.get("multistep")
    if ms:
        h, t = ms["held_out"], ms["train_loss"]
        print(f"  multi-step fit over H={ms['horizon']}: training loss {t['loss_before']:.3g} -> {t['loss_after']:.3g} "
              f"({t['iterations']} iterations); held out {h['one_step_fit']['loss']:.3g} -> {h['tuned']['loss']:.3g}")
        rows = [("held out, one-step fit", h["one_step_fit"]), ("held out, tuned", h["tuned"])]
        if "maneuvers" in ms:
            rows += [("maneuvers, one-step fit", ms["maneuvers"]["one_step_fit"]),
                     ("maneuvers, tuned", ms["maneuvers"]["tuned"])]
        for label, e in rows:
            cells = "".join(f"{e['rmse_pct_j1'][s]:>8.3f} /{e['rmse_pct_jH'][s]:>6.2f}" for s in r["modes"])
            print(f"  {label + ' (RMSE j=1 / j=H)':<34}{cells}")


def _print_constraint(r: dict, path: Path) -> None:
    size = f"{r['modes'][0]}+{r['modes'][1]} modes" if "modes" in r else f"{r['ellipsoids']} ellipsoids"
    print(f"constraint {r['kind']}: {size} ({r['binaries_per_step']} binaries per step), {r['seconds']} s -> {path}")
    for name in ("domain", "box", "trajectories", "near_boundary", "maneuvers"):
        if name in r:
            x = r[name]
            print(f"  {name:<15} coverage {100 * x['coverage']:6.2f} %   false feasible "
                  f"{100 * x['false_feasible']:6.2f} %   "
                  f"(feasible share {100 * x['feasible_share']:.1f} %, n={x['n']})")


def _sweep(ctx, grids: list[str], args) -> int:
    from mmps.fit.sweep import sweep_modes

    table = {g: sweep_modes(ctx, g) for g in grids}
    if args.json:
        print(json.dumps(table, indent=2))
        return 0
    for g, rows in table.items():
        print(f"grid {g}: one-step RMSE / max, % of range (held-out T grid | maneuvers), fit seconds")
        for row in rows:
            print(f"  {row['state']:<4} {row['modes']:<5} T {row['T_rmse_pct']:7.3f} /{row['T_max_pct']:6.2f}   "
                  f"man {row['man_rmse_pct']:7.3f} /{row['man_max_pct']:6.2f}   {row['seconds']:6.1f} s")
    return 0


def _numbers(text: str, option: str, kind=int) -> list:
    out = []
    for item in text.split(","):
        item = item.strip()
        if kind is float and item.lower() == "none":
            out.append(None)
            continue
        try:
            out.append(kind(item))
        except ValueError:
            raise MmpsError(f"{option}: expected comma-separated {'numbers or none' if kind is float else 'integers'}"
                            f", got {item!r}") from None
    return out


def _diagnose(args: argparse.Namespace) -> int:
    """The error budget of each controller on each maneuver and friction (mmps.bench.budget)."""
    from mmps.bench.budget import PlantSetup, error_budget
    from mmps.cli.simulate import load_reference
    from mmps.spec import load
    from mmps.spec.terms import with_mpc_terms
    from mmps.system.highfidelity import REFERENCE_DIR

    spec = Path(args.spec)
    problem = with_mpc_terms(load(spec), args.rate_bounds, args.rate_weights, args.actuator_lags)
    names = [c.strip() for c in args.diagnose.split(",") if c.strip()]
    for c in names:
        if c not in problem.controllers:
            from mmps.mpc.factory import controller_names, unknown

            raise unknown("controller", c, controller_names(problem))
    maneuvers = _numbers(args.maneuver, "--maneuver")
    mus = _numbers(args.mu, "--mu", float)
    rows = []
    for mu in mus:
        for m in maneuvers:
            ref = load_reference(problem, spec, m, REFERENCE_DIR if args.plant == "high-fidelity" else "maneuvers")
            for c in names:
                b = error_budget(problem, c, ref, steps=args.steps, horizon=args.horizon,
                                 plant=PlantSetup(args.plant, mu, str(spec)), **dict(args.stage))
                rows.append({"maneuver": m, "stage": dict(args.stage)} | b.as_dict())
                if not args.json:
                    _print_budget(rows[-1])
    if args.json:
        print(json.dumps(rows, indent=2))
    return 0


def _print_budget(r: dict) -> None:
    mu = "mu0" if r["mu"] is None else f"mu {r['mu']:g}"
    t, mx = r["mean"], r["max"]
    stage = "".join(f" {k}={v}" for k, v in r.get("stage", {}).items())
    print(f"{r['controller']}{stage} maneuver {r['maneuver']} {mu} Np={r['horizon']} ({r['plant']} plant): "
          f"tracking error mean {t['total']:.2f} % = floor {t['floor']:.2f} + constraint {t['constraint']:+.2f} "
          f"+ model {t['model']:+.2f}  (max {mx['total']:.2f} = {mx['floor']:.2f} {mx['constraint']:+.2f} "
          f"{mx['model']:+.2f}); dominant: {r['dominant']}")
    p = r.get("prediction")
    if p:
        one = ", ".join(f"{s} {v:.2f}" for s, v in p["one_step_rmse_pct"].items())
        hor = ", ".join(f"{s} {v:.2f}" for s, v in p["horizon_rmse_pct"].items())
        by = p["tracking_metric_by_step"]
        print(f"  prediction along the loop, RMSE % of range: one step {one}; at Np {hor}; in the tracking metric "
              f"{by[0]:.2f} (j=1) .. {by[-1]:.2f} (j=Np)")
    sp = r.get("split")
    if sp:
        print(f"  per step along the loop: error {sp['error_mean']:.2f} % = planned {sp['plan_mean']:.2f} + one-step "
              f"prediction {sp['prediction_mean']:+.2f}")
    c = r.get("conservatism")
    if c:
        print(f"  constraint along the loop: accepts {100 * c['coverage_mean']:.1f} % of the true feasible inputs "
              f"(min {100 * c['coverage_min']:.1f} %), {100 * c['false_feasible_mean']:.1f} % of its accepted are "
              f"infeasible; applied input on its boundary at {c['steps_on_A_boundary']} steps (true distance "
              f"there {c['true_distance_when_on_A_median']:.3f}), true violations {c['violations']}")
    runs = r["runs"]
    print("  runs: " + ", ".join(f"{k} {v['error_mean']:.2f} / {v['error_max']:.2f} % ({v['time_median_ms']:.0f} ms)"
                                 for k, v in runs.items()))
