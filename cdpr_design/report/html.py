"""The study report: one self-contained HTML file (figures as base64 PNG, no external URL).

:func:`render` turns a :class:`~.data.ReportData` into HTML text; :func:`write_report`
reads a results folder, renders it and writes the file atomically (and, with ``pdf``, the
same report printed to PDF by headless Chromium, see :mod:`.pdf`).
"""

from __future__ import annotations

import base64
import html
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from .._files import write_text_atomic
from ..errors import InputError
from ..limits.section import limit_section
from ..section import trace_slice
from . import figures
from . import pdf as pdf_mod
from .data import ReportData, held_equal, load_report
from .limits_figure import draw_limited_section

__all__ = ["render", "write_report"]

_CSS = """
body { font-family: system-ui, -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; margin: \
2em auto;
       max-width: 1150px; color: #222; line-height: 1.45; padding: 0 1em; }
h1 { margin-bottom: 0.1em; } h2 { border-bottom: 1px solid #ccc; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }
th { background: #f3f3f3; } td.l, th.l { text-align: left; }
img { max-width: 100%; display: block; margin: 0.6em 0; }
pre { background: #f7f7f7; padding: 0.8em; overflow-x: auto; font-size: 0.85em; }
.status { padding: 0.6em 1em; border-radius: 4px; background: #eef5ee; border: 1px solid #9c9; }
.status.running { background: #fff6e0; border-color: #e0b050; }
.note { color: #555; font-size: 0.9em; }
.bar { background: #ddd; height: 8px; width: 300px; border-radius: 4px; display: inline-block; \
vertical-align: middle; }
.bar span { background: #4c72b0; height: 8px; display: block; border-radius: 4px; }
figure { margin: 0; page-break-inside: avoid; break-inside: avoid; }
figcaption { color: #555; font-size: 0.85em; }
@media print { body { max-width: none; margin: 0; } h2 { page-break-after: avoid; } \
table { page-break-inside: avoid; } }
"""


def _e(x) -> str:
    return html.escape(str(x))


def _num(x, fmt: str = ".6g", none: str = "–") -> str:
    if x is None or (isinstance(x, float) and not np.isfinite(x)):
        return none
    return format(x, fmt)


def _table(header: list, rows: list, left: int = 1) -> str:
    """An HTML table; the first ``left`` columns left-aligned (text)."""

    def cells(tag, values):
        return "".join(
            f"<{tag}{' class=l' if k < left else ''}>{_e(v)}</{tag}>" for k, v in enumerate(values)
        )

    body = "".join(f"<tr>{cells('td', r)}</tr>" for r in rows)
    return f"<table><tr>{cells('th', header)}</tr>{body}</table>"


def _img(png: bytes, alt: str, caption: str = "") -> str:
    src = "data:image/png;base64," + base64.b64encode(png).decode("ascii")
    cap = f"<figcaption>{_e(caption)}</figcaption>" if caption else ""
    return f'<figure><img alt="{_e(alt)}" src="{src}">{cap}</figure>'


# -- sections -------------------------------------------------------------------------
def _status(d: ReportData) -> str:
    p = d.progress
    cls = "status" if p["finished"] else "status running"
    bar = f'<span class="bar"><span style="width:{100 * p["fraction"]:.0f}%"></span></span>'
    return f'<p class="{cls}"><b>{_e(p["text"])}</b> {bar}</p>'


def _gain(d: ReportData, row) -> str:
    base = d.baseline_volume
    return f"×{row['volume'] / base:.3f}" if base and row["feasible"] else "–"


def _key_figures(d: ReportData) -> str:
    rows = []
    for x in d.designs:
        r = x.row
        z = (
            f"{r['z_min']:.4g} .. {r['z_max']:.4g}"
            if r["z_min"] is not None and np.isfinite(r["z_min"])
            else "–"
        )
        height = r["z_max"] - r["z_min"] if z != "–" else None
        if r["task_box_fits"] is None:
            task = "no task box"
        else:
            task = (
                f"{'fits' if r['task_box_fits'] else 'does not fit'} (scale "
                f"{_num(r['task_box_scale'], '.3g')})"
            )
        rows.append(
            [
                x.label,
                x.trial_id,
                r["m"],
                _num(r["volume"], ".6g"),
                _num(r["volume_error"], ".2g"),
                _gain(d, r),
                z,
                _num(height, ".4g"),
                f"{r['components']} / {r['holes']}",
                _num(r["mean_margin"], ".3g"),
                task,
                _num(r["frame_volume"], ".4g"),
                "yes" if r["feasible"] else f"no: {r['reason']}",
            ]
        )
    head = [
        "design",
        "trial",
        "m",
        "volume [m³]",
        "± [m³]",
        "gain over baseline",
        "z-range [m]",
        "height [m]",
        "components / holes",
        "mean closure margin",
        "task box",
        "frame volume [m³]",
        "feasible",
    ]
    out = _table(head, rows)
    if d.best_info:
        b = d.best_info
        out += (
            f"<p>Best design: trial {b['trial_id']}"
            + (
                f", one of {b['pareto_size']} designs on the Pareto front (the one of "
                "largest volume)"
                if b["pareto_size"] > 1
                else ""
            )
            + f". Write it as a robot file with <code>cdpr-design best {_e(d.folder)}</code>, "
            f"then recompute its volume with <code>{_e(b['reproduce'])}</code>.</p>"
        )
    else:
        out += f"<p><b>No best design yet:</b> {_e(d.best_note)}.</p>"
    if not d.baselines:
        out += (
            '<p class="note">The study has no baseline trial (optimiser.baselines), so no gain '
            "is given.</p>"
        )
    return out


def _definition(d: ReportData) -> str:
    c = d.config
    rows = []
    for m, sp in c.designs.items():
        rows.append(
            [
                "design space",
                f"m = {m}: base anchors '{sp.base_mode}', attachments '{sp.attach_mode}', "
                f"symmetry '{sp.symmetry}', {len(sp.parameters)} parameters"
                + (f", frame scale {sp.frame_scale}" if sp.frame_scale else ""),
            ]
        )
    fb = next(iter(c.designs.values()))
    rows.append(["frame box [m]", _box_text(fb.frame)])
    rows.append(["platform box [m]", _box_text(fb.platform)])
    if c.orientation_space.variable:
        rows.append(
            [
                "orientations",
                "design variables: "
                + ", ".join(
                    f"{p.name} in [{p.low:g}, {p.high:g}]°"
                    if p.name != "orientation_scale"
                    else f"{p.name} in [{p.low:g}, {p.high:g}]"
                    for p in c.orientation_space.parameters
                )
                + "; the set is {T_k M}: the base set T_k after the mounting rotation M",
            ]
        )
        rows.append(
            [
                "best design's orientations (roll, pitch, yaw) [deg]",
                "; ".join(_rpy_text(r) for r in d.orientations_rpy),
            ]
        )
    else:
        rows.append(
            [
                "orientations (roll, pitch, yaw) [deg]",
                "; ".join(_rpy_text(r) for r in d.orientations_rpy),
            ]
        )
    rows.append(
        [
            "evaluation",
            f"tol {c.tol:g} (relative volume), z-range {c.z_range or 'whole frame'}, "
            f"{c.margin_samples} margin samples, time limit {_num(c.max_seconds, 'g')} s",
        ]
    )
    rows.append(
        [
            "objective",
            "maximise the orientation-set workspace volume"
            + (f"; minimise {', '.join(c.minimise)}" if c.minimise else "")
            + (f"; maximise {', '.join(c.maximise)}" if c.maximise else ""),
        ]
    )
    cons = []
    if c.task_box is not None:
        cons.append(f"task box {_box_text(np.asarray(c.task_box).reshape(3, 2).T)} must fit")
    if c.min_anchor_distance:
        cons.append(f"anchors and attachments at least {c.min_anchor_distance:g} m apart")
    if c.min_mean_margin is not None:
        cons.append(f"mean closure margin ≥ {c.min_mean_margin:g}")
    rows.append(["constraints", "; ".join(cons) or "none"])
    target = f"{c.trials} trials" if c.trials is not None else f"{c.hours:g} h"
    rows.append(
        [
            "optimiser",
            f"{c.sampler}, seed {c.seed}, target {target}; baselines: "
            f"{', '.join(c.baselines) or 'none'}",
        ]
    )
    return (
        _table(["what", "setting"], rows, left=2)
        + "<details><summary>study.toml as stored in the results "
        f"folder</summary><pre>{_e(d.study_text)}</pre></details>"
    )


def _box_text(box) -> str:
    lo, hi = np.asarray(box, dtype=float)
    return ", ".join(f"{a} {l:.4g} .. {h:.4g}" for a, l, h in zip("xyz", lo, hi))


def _rpy_text(r) -> str:
    return "(" + ", ".join(f"{a + 0.0:.3g}" for a in r) + ")"  # + 0.0: no "-0"


def _anchor_tables(d: ReportData) -> str:
    out = []
    for x in d.designs:
        if x.robot is None:
            continue
        rows = [
            [i + 1, *(f"{v:.4f}" for v in A), *(f"{v:.4f}" for v in b)]
            for i, (A, b) in enumerate(zip(x.robot.base, x.robot.platform))
        ]
        out.append(
            f"<h3>{_e(x.label)} (trial {x.trial_id})</h3>"
            + _table(["cable", "A x", "A y", "A z", "b x", "b y", "b z"], rows)
        )
    return (
        "<p>Base anchors A<sub>i</sub> in the world frame and platform attachments b<sub>i</sub> "
        "in the platform frame, metres.</p>" + "".join(out)
    )


def _orientation_volumes(d: ReportData) -> str:
    labels = [_rpy_text(r) for r in d.orientations_rpy]
    rows = []
    for k, label in enumerate(labels):
        rows.append(
            [label]
            + [
                _num(x.row["orientation_volumes"][k], ".6g")
                if x.row["orientation_volumes"] is not None
                else "–"
                for x in d.designs
            ]
        )
    note = (
        (
            "<p>The study varies the orientation set: each design has its own, and row k is the "
            "k-th orientation of each design's set (the labels are the best design's).</p>"
        )
        if d.config.orientation_space.variable
        else ""
    )
    if len(labels) > 1:
        rows.append(
            ["orientation set (all at once)"] + [_num(x.row["volume"], ".6g") for x in d.designs]
        )
        if not any(
            v is not None and np.isfinite(v)
            for x in d.designs
            for v in (x.row["orientation_volumes"] or [])
        ):
            note += (
                "<p>Each orientation's own volume is traced only with <code>[evaluation] "
                "orientation_volumes = true</code>: the set's volume is integrated from its own "
                "exact cross-sections.</p>"
            )
    return note + _table(
        ["orientation (roll, pitch, yaw) [deg]"] + [f"{x.label} [m³]" for x in d.designs], rows
    )


_IMPORTANCE_TEXT = {
    "fANOVA": (
        "optuna's fANOVA evaluator: the fraction of the volume's variance over the design space "
        "that each parameter explains, from a random forest (scikit-learn) fitted to the "
        "complete trials"
    ),
    "PED-ANOVA": (
        "optuna's PED-ANOVA evaluator, the fallback without scikit-learn: how much each "
        "parameter decides whether a trial reaches the top quarter of volumes"
    ),
}


def _importances(d: ReportData) -> str:
    out = ""
    if d.importances:
        method = d.importance_method or "PED-ANOVA"
        out += (
            f"<p>Parameter importances by <b>{_e(method)}</b> "
            f"({_e(_IMPORTANCE_TEXT.get(method, method))}).</p>"
        )
        out += _img(
            figures.png_bytes(figures.importance_figure(d.importances, method)),
            "parameter importances",
            f"Importance of each design parameter for the workspace volume ({method}). "
            "Parameters belong to the generator cable j of each symmetry orbit: base{j}_h is "
            "its anchor's height along its post, base{j}_s its position along its face, "
            "attach{j}_x/y/z its attachment in the platform box, all normalised to [0, "
            "1] in their box.",
        )
        for m, imp in d.importances.items():
            out += _table(
                [f"parameter (m = {m})", f"importance ({method})"],
                [[k, f"{v:.3f}"] for k, v in imp.items()],
            )
    if d.importance_note:
        out += f'<p class="note">Parameter importances: {_e(d.importance_note)}.</p>'
    return out


def _fig2(d: ReportData) -> str:
    """The Fig. 2 arrangement of the best design at
    mid-height (one exact cross-section, traced now)."""
    x = d.best
    if x is None or x.robot is None or x.row["z_min"] is None or not np.isfinite(x.row["z_min"]):
        return '<p class="note">No feasible best design: no cross-section to draw.</p>'
    z = (x.row["z_min"] + x.row["z_max"]) / 2
    R = x.rotations[0]
    sl = trace_slice(x.robot, z, R)
    title = (
        f"best design, z = {z:.4g} m, orientation {_rpy_text(d.orientations_rpy[0])}°: area "
        f"{sl.area:.6g} m²"
    )
    return _img(
        figures.png_bytes(figures.slice_figure(sl, title)),
        "cross-section arrangement",
        "The seed paper's Fig. 2 for the best design at mid-height: every curve det W_S = 0 of "
        "six cables (thin), their intersection points (dots), the exact boundary (thick) and the "
        "wrench-closure cross-section (shaded).",
    )


def _front(d: ReportData) -> str:
    """The Pareto front of a multi-objective study: figure and table."""
    f = d.front
    if f is None:
        return ""
    if f.empty:
        return "<h2>Pareto front</h2><p>No feasible trial yet.</p>"
    seconds = list(d.config.second_objectives)
    on = f[f["on_front"]].sort_values(seconds[0])
    rows = [
        [
            int(r.trial_id),
            _num(r.volume, ".6g"),
            *(_num(getattr(r, c), ".4g") for c in seconds),
            r.baseline if isinstance(r.baseline, str) else "",
        ]
        for r in on.itertuples()
    ]
    return (
        "<h2>Pareto front</h2>"
        + _img(
            figures.png_bytes(figures.front_figure(f)),
            "Pareto front",
            f"Volume against {', '.join(seconds)} for every feasible trial; the non-dominated "
            "ones (circles) form the front, the baselines (squares) are the reference designs.",
        )
        + _table(["trial", "volume [m³]", *seconds, "baseline"], rows, left=0)
    )


#: Row keys of the limited volumes and their labels.
_LIMITED = (
    ("interference_free_volume", "interference-free"),
    ("collision_free_volume", "collision-free"),
    ("length_limited_volume", "length-limited"),
    ("limited_volume", "all three limits"),
    ("wfw_volume", "wrench-feasible (WFW)"),
    ("limited_wfw_volume", "WFW within the limits"),
)


def _limits(d: ReportData) -> str:
    """The limited volumes of each design (what each limit costs) and the best design's
    cross-section at mid-height cut by the limits (issue 14)."""
    c = d.config
    if c.objective_volume == "wcw" and not (c.task_box_free or c.task_box_in_wfw):
        return ""
    keys = [
        (k, label)
        for k, label in _LIMITED
        if any(x.row.get(k) is not None and np.isfinite(x.row[k]) for x in d.designs)
    ]
    rows = []
    for x in d.designs:
        wcw = x.row["volume"]
        cells = [x.label, _num(wcw, ".6g")]
        for k, _ in keys:
            v = x.row.get(k)
            ok = v is not None and np.isfinite(v)
            cells.append(f"{_num(v, '.6g')} (−{_num(wcw - v, '.4g')})" if ok else "–")
        cells += [
            {True: "yes", False: "no", None: "–"}[x.row.get("task_box_free")]
            if c.task_box_free
            else "",
            {True: "yes", False: "no", None: "–"}[x.row.get("task_box_in_wfw")]
            if c.task_box_in_wfw
            else "",
        ]
        rows.append(cells)
    head = (
        ["design", "WCW volume [m³]"]
        + [f"{label} [m³] (lost)" for _, label in keys]
        + ["task box free of the limits", "task box in the WFW"]
    )
    out = (
        f"<h2>Limits</h2><p>The study maximises the <b>{_e(c.objective_volume)}</b> volume"
        + (f" (cable radius {c.cable_radius:g} m)" if c.cable_radius else "")
        + (f", cable lengths {c.lengths[0]:g}–{c.lengths[1]:g} m" if c.lengths else "")
        + ".</p>"
        + _table(head, rows)
    )
    x = d.best
    if (
        x is not None
        and x.robot is not None
        and x.row["z_min"] is not None
        and np.isfinite(x.row["z_min"])
    ):
        z = (x.row["z_min"] + x.row["z_max"]) / 2
        sl = trace_slice(x.robot, z, x.rotations[0])
        ls = limit_section(x.robot, sl, radius=c.cable_radius, lengths=c.lengths, home=c.home)
        fig, ax = figures.pyplot().subplots(figsize=(6.4, 5.6))
        draw_limited_section(
            ax,
            sl,
            ls,
            title=f"best design at z = {z:.4g} m: interference-free area "
            f"{ls.interference_free_area:.6g} of {sl.area:.6g} m²",
        )
        out += _img(
            figures.png_bytes(fig),
            "cross-section cut by the limits",
            "The best design's exact cross-section at mid-height with the interference segments "
            "of every cable pair, the forbidden collision polygons and the length circles; the "
            "shaded blue region is the interference-free region kept.",
        )
    return out


#: Tolerances [m] of the sensitivity table when the study states none (objective.robust).
REPORT_TOLERANCES = (5e-3, 1e-3)


def _sensitivity(d: ReportData) -> str:
    """The best design's volume sensitivity per anchor and attachment coordinate, what the
    tolerances may remove, and which anchors deserve precise mounting."""
    from ..robust import guaranteed_volume

    x = d.best
    if x is None or x.robot is None or not x.row.get("feasible") or not x.row["volume"]:
        return ""
    c = d.config
    da, db = c.robust or REPORT_TOLERANCES
    g = guaranteed_volume(x.robot, x.rotations, anchors=da, attachments=db, tol=c.tol)
    stated = (
        "the study's (objective.robust)"
        if c.robust
        else "assumed for this table; a study states its own with objective.robust"
    )
    lost_a = (
        np.abs(g.base).sum(axis=1) * da
    )  # per anchor: first-order loss of its worst mounting error
    lost_b = np.abs(g.platform).sum(axis=1) * db
    order = np.argsort(-lost_a)
    precise = ", ".join(str(int(i) + 1) for i in order[: min(3, len(order))] if lost_a[i] > 0)
    rows = [
        [
            i + 1,
            *(_num(v, ".4g") for v in g.base[i]),
            _num(lost_a[i], ".4g"),
            *(_num(v, ".4g") for v in g.platform[i]),
            _num(lost_b[i], ".4g"),
        ]
        for i in range(x.robot.m)
    ]
    head = [
        "cable",
        "dV/dA_x",
        "dV/dA_y",
        "dV/dA_z",
        f"lost at ±{da * 1e3:g} mm [m³]",
        "dV/db_x",
        "dV/db_y",
        "dV/db_z",
        f"lost at ±{db * 1e3:g} mm [m³]",
    ]
    fig = figures.sensitivity_figure(x.robot, g.base, next(iter(c.designs.values())).frame)
    return (
        "<h2>Sensitivity to mounting tolerances</h2>"
        f"<p>The best design's volume derivative per base anchor and attachment coordinate [m³/m] "
        "(exact shape derivative), and the volume each cable's worst mounting error removes, to "
        f"first order, at ±{da * 1e3:g} mm per anchor coordinate and ±{db * 1e3:g} mm per "
        f"attachment coordinate ({_e(stated)}). Together these tolerances may remove "
        f"{_num(g.loss, '.4g')} m³ of {_num(g.volume, '.6g')} m³: the volume guaranteed for "
        f"every robot built within them is <b>{_num(g.guaranteed, '.6g')} m³</b>. Mount anchors "
        f"{precise or '–'} most precisely.</p>"
        + _table(head, rows, left=0)
        + _img(
            figures.png_bytes(fig),
            "volume sensitivity to the anchors",
            "Arrows at the base anchors along dV/dA_i, scaled by its magnitude: moving an anchor "
            "along its arrow grows the workspace fastest, and a long arrow asks for precise "
            "mounting.",
        )
    )


def _reasons(d: ReportData) -> str:
    r = d.reasons
    n = len(d.trials)
    h = d.health
    health = (
        (
            f"<p>Evaluations: {h['warnings']} of {n} trials logged warnings, {h['failed']} "
            f"failed, {h['timed_out']} of them out of time.</p>"
        )
        if h
        else ""
    )
    if r is None or r.empty:
        return health + f"<p>All {n} complete trials are feasible.</p>"
    bad = int(r["trials"].sum())
    return (
        health + f"<p>{bad} of {n} complete trials are infeasible and score a volume of 0. Their "
        "reasons, with the numbers replaced by #:</p>"
        + _table(
            ["reason", "trials", "example"],
            [[k, c, e] for k, c, e in r.itertuples(index=False)],
            left=3,
        )
    )


def _per_m(d: ReportData) -> str:
    if d.per_m is None:
        return ""
    cost = d.config.cost
    header = ["m", "trials", "feasible", "best volume [m³]", "best trial", "its tol"]
    header += ["trials per tol", "cables", "motors"]
    if cost:
        header.append(f"cables and motors [{cost['unit']}]" if cost["unit"] else "cost")
    rows = []
    for r in d.per_m.itertuples(index=False):
        row = [r.m, r.trials, r.feasible, _num(r.best_volume, ".6g")]
        row.append(
            "–" if r.best_trial is None or r.best_trial != r.best_trial else int(r.best_trial)
        )
        row.append(_num(r.best_tol, "g"))
        row.append(", ".join(f"{n} at {t:g}" for t, n in r.per_tol.items()) or "–")
        row += [r.m, r.m]
        if cost:
            row.append(_num(r.m * (cost["cable"] + cost["motor"]), ".6g"))
        rows.append(row)
    same = held_equal(d.config)
    held = " and ".join(k for k in ("frame", "platform") if same[k])
    varies = " and ".join(k for k in ("frame", "platform") if not same[k])
    held_text = (
        [f"Every cable count is designed in the same {held} box{'es' if ' and ' in held else ''}"]
        if held
        else []
    )
    if varies:
        held_text.append(
            f"the {varies} box{'es' if ' and ' in varies else ''} differ between counts"
        )
    html = "<h2>Cable counts</h2>"
    html += (
        "<p>"
        + "; ".join(held_text).capitalize()
        + ". A count costs m cables and m motors"
        + (
            f" ({_num(cost['cable'], 'g')} and {_num(cost['motor'], 'g')} {_e(cost['unit'])} "
            "each, as the study file states)"
            if cost
            else " (the study file states no prices: [cost] cable, motor)"
        )
        + ". Under successive halving a count's trials ran at the tolerances of the rungs it "
        "reached (trials per tol).</p>"
    )
    html += _table(header, rows, left=0)
    caption = (
        "Best workspace volume per cable count (bars) over the volume of every feasible trial "
        "(dots)."
    )
    if d.spread is not None:
        html += (
            f"<p>Best volume [m³] per cable count in {len(d.runs)} runs of this study under "
            "different sampler seeds, the first this folder's:</p>"
            + _table(
                ["m"] + list(d.runs) + ["median", "range"],
                [
                    [m]
                    + [_num(v, ".6g") for v in best + (med,)]
                    + [f"{_num(lo, '.6g')} – {_num(hi, '.6g')}"]
                    for m, _, best, med, lo, hi in d.spread.itertuples(index=False)
                ],
                left=0,
            )
        )
        caption = (
            f"Best workspace volume per cable count: the median of {len(d.runs)} seeds' best "
            "(bars), their range (error bars) and each seed's best (markers), over the volume "
            "of every feasible trial of this folder's run (dots)."
        )
    figure = figures.per_m_figure(d.per_m, d.trials, d.spread, d.runs)
    html += _img(figures.png_bytes(figure), "best volume per cable count", caption)
    if d.per_m_designs:
        frame_box = next(iter(d.config.designs.values())).frame
        html += _img(
            figures.png_bytes(figures.robots_figure(d.per_m_designs, frame_box)),
            "winning design of each cable count",
            "The best feasible design of each cable count, side by side, in the frame: "
            "anchors, cables and the platform at its workspace's centre.",
        )
    return html


def render(d: ReportData) -> str:
    """The report of ``d`` as one HTML document (every figure embedded as a data: URI)."""
    c = d.config
    frame_box = next(iter(c.designs.values())).frame
    labels = [_rpy_text(r) for r in d.orientations_rpy]
    designs = d.designs
    parts = [
        f"<h1>Design report: {_e(c.name)}</h1>",
        f"<p>{_e(c.description)}</p>" if c.description else "",
        f'<p class="note">Results folder <code>{_e(d.folder)}</code>; report written '
        f"{datetime.now(timezone.utc):%Y-%m-%d %H:%M} UTC by cdpr-design. Lengths in metres, "
        "areas in m², volumes in m³; the workspace is the wrench-closure workspace (WCW) "
        "traced exactly.</p>",
        _status(d),
        "<h2>Key figures</h2>",
        _key_figures(d),
        "<h2>Study definition</h2>",
        _definition(d),
    ]
    if designs:
        parts += [
            "<h2>Designs</h2>",
            _img(
                figures.png_bytes(figures.robots_figure(designs, frame_box)),
                "designs in 3-D",
                "Frame box (grey), base anchors (black, numbered), cables (blue) and the "
                "platform (red box of its attachments) placed at the workspace centre, "
                "first orientation of the set.",
            ),
            _anchor_tables(d),
            "<h2>Workspaces</h2>",
            _img(
                figures.png_bytes(figures.workspaces_figure(designs, frame_box, labels)),
                "workspaces",
                "Logged cross-section outlines stacked in 3-D (holes in red) and the area "
                "profile A(z) computed from the logged loops.",
            ),
            _fig2(d),
            "<h3>Volume per orientation</h3>",
            _orientation_volumes(d),
            "<h2>Baseline against best</h2>",
            _img(
                figures.png_bytes(
                    figures.comparison_figure(
                        designs, labels, frame_box[:, 2], c.task_box is not None
                    )
                ),
                "baseline against best",
                "Volume, z-range, mean closure margin"
                + (" and task-box scale" if c.task_box is not None else "")
                + " of each design.",
            ),
        ]
    if d.trials["feasible"].any():
        parts.append(
            _img(
                figures.png_bytes(figures.trials_figure(d.trials)),
                "trials",
                "Every feasible trial: volume against the mean closure margin (how deep inside "
                "the workspace the cables stay balanced) and against the height of the workspace.",
            )
        )
    parts += [
        "<h2>Optimisation history</h2>",
        _img(
            figures.png_bytes(figures.history_figure(d.history)),
            "optimisation history",
            "Each complete trial's volume and the best so far, against the trial number and "
            "the time.",
        ),
        _front(d),
        _limits(d),
        _sensitivity(d),
        _importances(d),
        _per_m(d),
        "<h2>Infeasible trials</h2>",
        _reasons(d),
    ]
    body = "\n".join(p for p in parts if p)
    return (
        f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f'<meta name="viewport" content="width=device-width, initial-scale=1">'
        f'<link rel="icon" href="data:,"><title>{_e(c.name)}: design report</title>'
        f"<style>{_CSS}</style></head><body>\n{body}\n</body></html>\n"
    )


def write_report(
    results, out=None, pdf: bool = False, storage: str | None = None, seeds=()
) -> list[Path]:
    """Write the report of the results folder ``results``; returns the files written.

    ``storage`` is the study's optuna RDB URL when it ran on one (``optimise --storage``):
    trial states (running, failed) and importances come from there instead of the journal.
    ``seeds`` are results folders of the same study under other seeds: the cable-count
    section gives the spread of the best volume per m across the runs.

    ``out`` is the HTML file (default ``results/report.html``); with ``pdf`` the same report
    is also printed by headless Chromium to the PDF beside it (``out`` may then name the
    ``.pdf`` file instead).  Every file is written atomically; nothing is written when
    reading, rendering or printing fails.
    """
    folder = Path(results)
    target = Path(out) if out else folder / "report.html"
    allowed = {".html", ".pdf"} if pdf else {".html"}
    if target.suffix.lower() not in allowed:
        raise InputError(
            f"--out: expected a {' or '.join(sorted(allowed))} file name, got {str(target)!r}"
        )
    html_path, pdf_path = target.with_suffix(".html"), target.with_suffix(".pdf")
    chromium = pdf_mod.find_chromium() if pdf else None  # fail before any work
    text = render(load_report(folder, storage=storage, seeds=seeds))
    if pdf:
        pdf_mod.print_pdf(text, pdf_path, chromium)
    write_text_atomic(html_path, text)
    return [html_path] + ([pdf_path] if pdf else [])
