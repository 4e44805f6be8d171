"""Rendering (issue 17): `appear render` on the sample scenes by each method, the AOVs, the effect
plan per scene, the estimated error against samples and seconds, and the comparison with
Blender's Cycles where blender is installed (tests/external/compare_cycles.py)."""

import json
import math
import os
import shutil

from .context import SectionSkipped
from .page import esc, figure, number, table, thumbs

HERE = os.path.dirname(os.path.abspath(__file__))
COMPARE = os.path.join(HERE, "..", "..", "tests", "external", "compare_cycles.py")


def scene_path(ctx, name):
    p = os.path.join(ctx.samples.root, "scenes", name)
    if not os.path.exists(p):
        raise SectionSkipped(f"the sample scene {name} is not there: run scripts/fetch-samples")
    return p


def render(ctx, label, scene, method, spp, size, stem):
    exr = ctx.path(stem + ".exr")
    report = ctx.appear("render", scene, "--method", method, "--spp", spp, "--size", size,
                        "-o", exr)
    frame = report["images"][0]["frames"][0]
    return {"label": label, "method": method, "exr": exr, "png": ctx.path(stem + ".png"),
            "plan": frame["plan"], "stats": frame["stats"]}


def layer_png(ctx, exr, channels, out, scale=1.0, offset=0.0):
    args = [exr, "--ch", channels, "--chnames", "R,G,B"]
    if scale != 1.0 or offset != 0.0:
        args += ["--mulc", f"{scale},{scale},{scale}", "--addc", f"{offset},{offset},{offset}"]
    ctx.tool("oiiotool", *args, "--colorconvert", "linear", "sRGB", "-d", "uint8", "-o", out)
    return out


def svg_lines(series, xlabel, title):
    """Log-log lines, series {label: [(x, y)]} with positive values."""
    w, h, m = 520, 300, 52
    pts = [p for s in series.values() for p in s if p[0] > 0 and p[1] > 0]
    if len(pts) < 2:
        return ""
    lx = [math.log10(p[0]) for p in pts]
    ly = [math.log10(p[1]) for p in pts]
    x0, x1 = min(lx), max(lx) + 1e-9
    y0, y1 = min(ly) - 0.05, max(ly) + 0.05

    def sx(v):
        return m + (math.log10(v) - x0) / (x1 - x0) * (w - 2 * m)

    def sy(v):
        return h - m - (math.log10(v) - y0) / (y1 - y0) * (h - 2 * m)

    colours = ["#c0392b", "#2e86c1", "#27ae60", "#8e44ad", "#d68910"]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
           'font-family="sans-serif" font-size="11">',
           f'<text x="{w / 2}" y="14" text-anchor="middle">{esc(title)}</text>',
           f'<line x1="{m}" y1="{h - m}" x2="{w - m}" y2="{h - m}" stroke="black"/>',
           f'<line x1="{m}" y1="{m}" x2="{m}" y2="{h - m}" stroke="black"/>',
           f'<text x="{w / 2}" y="{h - 14}" text-anchor="middle">{esc(xlabel)} (log)</text>',
           f'<text x="12" y="{h / 2}" transform="rotate(-90 12 {h / 2})" '
           'text-anchor="middle">estimated relative RMSE (log)</text>']
    for v in sorted({p[0] for p in pts})[::2]:
        out.append(f'<text x="{sx(v):.1f}" y="{h - m + 14}" text-anchor="middle">{v:.3g}</text>')
    for e in (0.003, 0.01, 0.03, 0.1, 0.3, 1.0):
        if y0 <= math.log10(e) <= y1:
            out.append(f'<text x="{m - 4}" y="{sy(e) + 4:.1f}" text-anchor="end">{e:g}</text>')
    for k, (label, s) in enumerate(series.items()):
        c = colours[k % len(colours)]
        line = " ".join(f"{sx(x):.1f},{sy(y):.1f}" for x, y in s if x > 0 and y > 0)
        out.append(f'<polyline fill="none" stroke="{c}" stroke-width="2" points="{line}"/>')
        out.append(f'<text x="{w - m - 4}" y="{m + 14 * k}" fill="{c}" text-anchor="end">'
                   f'{esc(label)}</text>')
    return "\n".join(out + ["</svg>"])


def write_svg(ctx, name, svg):
    path = ctx.path(name)
    with open(path, "w") as f:
        f.write(svg)
    return path


def cycles_part(ctx):
    if not shutil.which("blender"):
        return ("<p>The comparison with Blender's Cycles is not shown: blender is not installed. "
                "<code>scripts/deps --external</code> installs it (Debian's blender, ~90 MB); "
                "<code>scripts/test --external</code> runs the comparison as a test, and this "
                "section shows it live once it is there (docs/rendering.md has the figures of "
                "the last run).</p>\n"), {"cycles": "blender not installed"}
    if ctx.quick:
        return ("<p>The comparison with Blender's Cycles runs in the full report (about three "
                "minutes), not in quick mode.</p>\n"), {"cycles": "skipped in quick mode"}
    out = ctx.folder("cycles")
    ctx.run(["python3", os.path.abspath(COMPARE), "--appear", ctx.binary("plugins/cli/appear"),
             "--samples", ctx.samples.root, "--out", out, "--quick"])
    summary = json.load(open(os.path.join(out, "cycles.json")))["scenes"]
    rows = [[esc(name), f"{100 * s['mean_relative_difference']:+.2f}%",
             number(s["rel_rmse_converged"]), number(s["noise_rel_rmse_converged"]["appear"]),
             number(s["noise_rel_rmse_converged"]["cycles"]), number(s["bias_rel_rmse"]),
             number(s["mean_de00_display"]),
             f"{s['seconds_converged']['appear']:.1f} / {s['seconds_converged']['cycles']:.1f}"]
            for name, s in summary.items()]
    pictures = []
    for name in summary:
        for who in ("appear", "cycles"):
            png = os.path.join(out, name, f"{who}_1024.png")
            if os.path.exists(png):
                pictures.append(figure(ctx.rel(png), f"{esc(name)}: {who}, 1024 spp"))
    html = ("<p>Against Blender's Cycles (the mapping and its limits in docs/rendering.md), "
            "both renderers at 1024 samples per pixel, the same size and bounce limit:</p>\n" +
            table(["scene", "mean appear vs Cycles", "relative RMSE", "noise appear",
                   "noise Cycles", "bias (noise removed)", "mean ΔE00 (display)",
                   "seconds appear / Cycles"], rows) + thumbs(pictures) +
            figure(ctx.rel(os.path.join(out, "cycles.svg")),
                   "each renderer against the other's converged image", "wide"))
    return html, {"cycles": {n: {"bias": s["bias_rel_rmse"], "mean_de00": s["mean_de00_display"]}
                             for n, s in summary.items()}}


def run(ctx):
    cornell = scene_path(ctx, "cornell_box.json")
    spp = 16 if ctx.quick else 64
    box, wide = ("128x128", "160x120") if ctx.quick else ("256x256", "320x240")
    frames = [render(ctx, "Cornell box: direct light", cornell, "direct", 1, box, "cornell_direct"),
              render(ctx, "Cornell box: path traced", cornell, "path", spp, box, "cornell_path"),
              render(ctx, "Cornell box: one-bounce gather", cornell, "gather", spp // 2, box,
                     "cornell_gather")]
    for name, label in (("bunny_glossy_floor.json", "bunny on a glossy floor"),
                        ("bunny_sunset.json", "bunny under the sunset panorama"),
                        ("spider_forest.json", "textured spider under the forest panorama")):
        p = os.path.join(ctx.samples.root, "scenes", name)
        if os.path.exists(p):
            frames.append(render(ctx, label, p, "path", spp, wide, os.path.splitext(name)[0]))
    pictures = [figure(ctx.rel(f["png"]), esc(f"{f['label']}, {f['stats']['spp']} spp, "
                                              f"{f['stats']['seconds']['render']:.2f} s"))
                for f in frames]
    path = frames[1]["exr"]
    aovs = [figure(ctx.rel(layer_png(ctx, path, "direct.R,direct.G,direct.B",
                                     ctx.path("aov_direct.png"))), "direct"),
            figure(ctx.rel(layer_png(ctx, path, "indirect_diffuse.R,indirect_diffuse.G,"
                                     "indirect_diffuse.B", ctx.path("aov_indirect.png"))),
                   "indirect diffuse"),
            figure(ctx.rel(layer_png(ctx, path, "albedo.R,albedo.G,albedo.B",
                                     ctx.path("aov_albedo.png"))), "albedo (kd)"),
            figure(ctx.rel(layer_png(ctx, path, "normal.X,normal.Y,normal.Z",
                                     ctx.path("aov_normal.png"), 0.5, 0.5)), "normal")]
    effects = [d["effect"] for d in frames[0]["plan"]["decisions"]]
    plan_rows = []
    for f in frames:
        on = {d["effect"]: d for d in f["plan"]["decisions"]}
        plan_rows.append([esc(f["label"])] + [
            ("on" if on[e]["on"] else "off") + f'<br><small>{esc(on[e]["reason"])}</small>'
            if e == "bounces" else ("on" if on[e]["on"] else "off") for e in effects])
    speed_rows = [[esc(f["label"]), f["stats"]["spp"], number(f["stats"]["seconds"]["render"]),
                   number(f["stats"]["rays"] / 1e6), number(f["stats"]["mrays_per_second"]),
                   number(f["stats"]["convergence"][-1]["estimated_relative_error"] or 0)]
                  for f in frames]
    by_spp = {f["label"]: [(c["spp"], c["estimated_relative_error"])
                           for c in f["stats"]["convergence"] if c["estimated_relative_error"]]
              for f in frames if f["method"] != "direct"}
    by_time = {f["label"]: [(c["seconds"], c["estimated_relative_error"])
                            for c in f["stats"]["convergence"] if c["estimated_relative_error"]]
               for f in frames if f["method"] != "direct"}
    spp_svg = write_svg(ctx, "error_vs_spp.svg", svg_lines(by_spp, "samples per pixel",
                                                           "estimated error against samples"))
    time_svg = write_svg(ctx, "error_vs_seconds.svg", svg_lines(by_time, "seconds",
                                                                "estimated error against time"))
    cycles_html, cycles_numbers = cycles_part(ctx)
    ctx.numbers = {"frames": {f["label"]: {"spp": f["stats"]["spp"],
                                           "seconds": f["stats"]["seconds"]["render"],
                                           "mrays_per_second": f["stats"]["mrays_per_second"]}
                              for f in frames}, **cycles_numbers}
    return ("<p><code>appear render</code> on the sample scenes (docs/rendering.md): each frame "
            "writes a linear EXR with AOV layers, a display PNG and a JSON of its effect plan and "
            "statistics.</p>\n" + thumbs(pictures) +
            "<p>The path-traced Cornell box's AOVs (the EXR's layers):</p>\n" + thumbs(aovs) +
            "<p>The effect plan per frame (what each scene calls for):</p>\n" +
            table(["frame"] + [esc(e) for e in effects], plan_rows) +
            "<p>Cost and the estimated error after the last pass (relative RMSE the noise "
            "accounts for):</p>\n" +
            table(["frame", "spp", "seconds", "Mrays", "Mrays/s", "estimated error"],
                  speed_rows) +
            thumbs([figure(ctx.rel(spp_svg), "error against samples per pixel"),
                    figure(ctx.rel(time_svg), "error against seconds")]) + cycles_html)
