"""Colour manifolds of real classes (thesis ch. 7): photographs with alpha, the sky of HDR
environment maps, skin and leaves from measured reflectances; PCA, geodesic MDS and the SOM side
by side as strips, patches, palettes and RGB-cube views, with the quality table; a family (the
sky over a day); and the analytic checks of the sweeps."""

import csv
import os
import shutil
import statistics

from .context import SectionSkipped
from .page import csv_table, esc, figure, table, thumbs

METHODS = ("pca", "mds", "som")
SKIES = ("night.exr", "sunrise.exr", "courtyard.exr", "sunset.exr")


def classes(ctx):
    """(name, description, histogram arguments, kept fraction) of every class the samples have."""
    s, out = ctx.samples, []
    for name, needle, what in (
            ("fruit", "stamps/food/fruit/", "tuxpaint fruit stamps, alpha as mask"),
            ("vegetables", "stamps/food/vegetables/", "tuxpaint vegetable stamps, alpha as mask"),
            ("flowers", "stamps/plants/flowers/", "tuxpaint flower stamps, alpha as mask")):
        if s.folder_of(needle):
            out.append((name, what, [s.folder_of(needle), "--mask", "alpha"], 0.15))
    skies = [s.path_of(n) for n in SKIES if s.path_of(n)]
    if skies:
        out.append(("sky", "upper half of Blender's HDR world maps, exposed to their 99th "
                    "percentile", [*skies, "--mask", "none", "--region", "top"], 0.15))
    for name, mat, label, what in (
            ("skin", "sur_vrhel.mat", "^skin", "Vrhel et al.'s reflectances labelled skin"),
            ("leaves", "sur_krinov.mat", "leaf", "Krinov's reflectances of leaves")):
        if s.path_of(mat):
            out.append((name, what + ", under D65, CIE 1931 observer",
                        [s.path_of(mat), "--label", label], 1.0))
    if ctx.quick:
        out = [c for c in out if c[0] in ("fruit", "skin")]
    return out


def one_class(ctx, name, what, inputs, keep, rows, records):
    """Histogram, six manifolds, their quality and pictures; returns the class's figures."""
    ctx.progress(name)
    cmh = ctx.path(f"{name}.cmh")
    h = ctx.appear("manifold", "histogram", *inputs, "-o", cmh)
    strips, cubes = [], []
    for method in METHODS:
        for dim in (1, 2):
            stem = f"{name}-{method}{dim}"
            cmf = ctx.path(stem + ".cmf")
            b = ctx.appear("manifold", "build", cmh, "--class", name, "--method", method,
                           "--dim", dim, "--keep", keep, "-o", cmf)
            q = ctx.appear("manifold", "inspect", cmf, "--histogram", cmh, "--keep", keep,
                           "--strip", ctx.path(stem + ".png"),
                           "--cube", ctx.path(stem + "-cube.png"))["quality"]
            records.append({"class": name, "method": method, "dim": dim,
                            "kept_colours": b["kept_colours"], "build_s": b["seconds"],
                            "bytes": b["bytes"], "coverage_mean": q["coverage_mean_de00"],
                            "coverage_p95": q["coverage_p95_de00"],
                            "turning_angle_deg": q["turning_angle_deg"],
                            "density_spearman": q["density_correlation"]})
            if dim == 1:
                first = not any(r[0] == esc(name) for r in rows)
                rows.append([esc(name) if first else "", f"{method} 1D",
                             b["kept_colours"] if first else "",
                             f"{q['coverage_mean_de00']:.2f} / {q['coverage_p95_de00']:.2f}",
                             f"{q['turning_angle_deg']:.1f}°", f"{q['density_correlation']:.2f}",
                             f"{1000 * b['seconds']:.1f}", b["bytes"]])
            strips.append(figure(ctx.rel(ctx.path(stem + ".png")), f"{method} {dim}D", ""))
            cubes.append(figure(ctx.rel(ctx.path(stem + "-cube.png")), f"{method} {dim}D in RGB",
                                ""))
    palette = ctx.path(f"{name}-palette.png")
    ctx.appear("manifold", "palette", ctx.path(f"{name}-som1.cmf"), "-n", 8, "-o", palette,
               json_out=False)
    strips.append(figure(ctx.rel(palette), "8 colours, equal arc length", ""))
    return (f"<h3>{esc(name)}</h3><p>{esc(what)}; {h['images']} inputs.</p>\n" + thumbs(strips) +
            thumbs(cubes))


def sky_family(ctx):
    members = [(t, ctx.samples.path_of(n)) for t, n in zip((0, 0.25, 0.5, 0.75), SKIES)]
    members = [(t, p) for t, p in members if p]
    if len(members) < 2 or ctx.quick:
        return ""
    picture = ctx.path("sky-family.png")
    args = ["manifold", "family", "--class", "sky", "--method", "mds", "--mask", "none",
            "--region", "top", "-o", ctx.path("family", "sky.json"), "--picture", picture]
    for t, p in members:
        args += ["--member", f"{t}:{p}"]
    ctx.appear(*args)
    return ("<h3>A parametrised family: the sky over a day</h3><p>One MDS curve per environment "
            "map (night 0, sunrise 0.25, courtyard by day 0.5, sunset 0.75), interpolated between "
            "them: time runs left to right, each column is the manifold at that time "
            "(<code>appear manifold family</code>).</p>" + figure(ctx.rel(picture), "") + "\n")


def analytic(ctx):
    csv = os.path.join(ctx.bench_dir, "manifold_analytic.csv")
    t = csv_table(csv)
    if not t:
        return ("<p>The analytic checks (colours on a helix and a loop, where the answer is "
                "known) appear here after <code>scripts/bench</code>.</p>\n")
    return ("<h3>Analytical checks</h3><p>Colours on a helix (the first half four times denser) "
            "and on a closed loop in linear RGB, every bin kept (<code>appear_sweep_manifold_"
            "analytic</code>): |ρ| is Spearman's correlation between the true curve parameter and "
            "the manifold coordinate of each colour's projection (1: the curve is recovered in "
            "order; meaningless on the loop, which has no first colour).</p>\n" + t)


def background_removal(ctx):
    """Background removal against true masks (tests/bench/background_iou_bench.sh): IoU per
    method and half, the worst composites named."""
    path = os.path.join(ctx.bench_dir, "background_iou.csv")
    if not os.path.exists(path):
        return ("<p>Background removal against true masks appears here after "
                "<code>scripts/bench</code>.</p>\n")
    with open(path) as f:
        records = list(csv.DictReader(f))
    rows, worst = [], []
    for method in sorted({r["method"] for r in records if "method" in r}):
        for half in ("tune", "held-out"):
            got = sorted((float(r["iou"]), r["composite"], float(r["kept_share"]),
                          float(r["true_share"]))
                         for r in records if r["method"] == method and r["set"] == half)
            if not got:
                continue
            decile = got[: max(1, len(got) // 10)]
            rows.append([esc(method), half, len(got),
                         f"{statistics.median(g[0] for g in got):.3f}",
                         f"{statistics.mean(g[0] for g in decile):.3f}",
                         f"{statistics.median(g[2] for g in got):.2f}"])
            worst += [[esc(method), esc(g[1]), f"{g[0]:.3f}", f"{g[2]:.2f}", f"{g[3]:.2f}"]
                      for g in decile]
    return ("<h3>Background removal against true masks</h3><p>The fruit cut-outs over real "
            "photographs (the studio-light worlds, baboon, butterfly), two scales each; the mask "
            "of <code>appear manifold build --mask background</code> against the cut-out's alpha "
            "(appear: as shipped, the flood fill and the cut; appear-flood: the thesis's flood "
            "fill alone, <code>--bg-refine 0</code>), and OpenCV's GrabCut from the border as the "
            "baseline (the even-numbered cut-outs may be tuned on, the odd-numbered are held "
            "out).</p>\n" +
            table(["method", "half", "composites", "median IoU", "worst decile IoU",
                   "median share kept"], rows, left=2) +
            "<p>The worst composites (true share: the fruit's part of the image):</p>\n" +
            table(["method", "composite", "IoU", "share kept", "true share"], worst, left=2) +
            worst_pictures(ctx))


def worst_pictures(ctx):
    """The bench's pictures of the worst decile: composite, true mask, the method's mask."""
    folder = os.path.join(ctx.bench_dir, "background_iou_worst")
    if not os.path.isdir(folder):
        return ""
    figures = []
    for name in sorted(os.listdir(folder)):
        dst = ctx.path("background-worst-" + name)
        shutil.copyfile(os.path.join(folder, name), dst)
        figures.append(figure(ctx.rel(dst), esc(os.path.splitext(name)[0]) +
                              ": composite, true mask, found mask", "wide"))
    return "".join(figures)


def run(ctx):
    if not ctx.samples.fetched:
        raise SectionSkipped("samples not fetched: run scripts/fetch-samples")
    rows, records, pictures = [], [], ""
    for c in classes(ctx):
        pictures += one_class(ctx, *c, rows, records)
    ctx.numbers = {"manifolds": records}
    intro = ("<p>Each class is sampled into a 16³ CIELAB histogram (<code>appear manifold "
             "histogram</code>), the densest bins are kept (α = 15%, all bins for the small "
             "reflectance sets), and PCA, geodesic MDS and the SOM reduce them to a curve (1D, the "
             "slider) and a patch (2D) (<code>appear manifold build</code>). Coverage is the "
             "density-weighted CIEDE2000 from the kept colours to the manifold (lower is better), "
             "smoothness the mean turning angle of the grid, density the Spearman correlation "
             "between a colour's density and the slider length given to it (<code>appear manifold "
             "inspect --histogram</code>).</p>\n")
    return (intro + table(["class", "method", "kept colours", "coverage mean / p95 ΔE00",
                           "turning angle", "density ρ", "build ms", ".cmf bytes"], rows) +
            pictures + sky_family(ctx) + analytic(ctx) + background_removal(ctx))
