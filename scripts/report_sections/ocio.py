"""Manifold looks in OpenColorIO: the fruit SOM curve baked by `appear ocio bake` into a CLF and a
config.ocio that the stock ociocheck validates and the stock ocioconvert applies, next to the
exact look (`appear ocio apply --quality exact`) and their CIEDE2000 map; plus the LUT-size
sweep's table."""

import os
import shutil

from .context import SectionSkipped
from .page import csv_table, esc, table

PHOTOS = ("Apricot_whole.png", "Cherry_Stella.png", "Strawberry2.png", "mango.png")
LOOK = ("--strength", "0.7", "--radius", "10")


def sweep_table(ctx):
    t = csv_table(os.path.join(ctx.bench_dir, "ocio.csv"))
    if not t:
        return ("<p>The LUT size table appears here after <code>scripts/bench</code> (scripts/"
                "demo runs it).</p>\n")
    html = ("<p>What accuracy costs in time and space (<code>appear_sweep_ocio</code>, error "
            "against the exact transform):</p>\n" + t)
    apply = csv_table(os.path.join(ctx.bench_dir, "ocio_apply.csv"))
    if apply:
        html += ("<p><code>appear ocio apply --quality table</code> against the stock "
                 "<code>ocioconvert</code> applying the same look baked by appear, whole processes "
                 "on one 12 MPixel half-float EXR, milliseconds (first runs after dropping the page "
                 "cache, and the median of repeat runs; <code>tests/bench/ocio_apply_bench.sh"
                 "</code>):</p>\n" + apply)
    return html


def one_photo(ctx, src, cmf, looks, look_name):
    """The photograph as the stock ocioconvert applies the baked look and as the exact look does;
    returns the pictures (original, baked, exact, ΔE00 map) and the ΔE00 statistics."""
    stem = os.path.splitext(os.path.basename(src))[0]
    work = {k: ctx.path("work", f"{stem}.{k}.exr") for k in ("linear", "baked", "exact")}
    # Alpha dropped first (OCIO's tools and appear treat it differently); linear light, the
    # looks' process space.
    ctx.tool("oiiotool", src, "--ch", "R,G,B", "--colorconvert", "sRGB", "linear", "-d", "float",
             "-o", work["linear"])
    ctx.tool("ocioconvert", work["linear"], "Linear Rec.709", work["baked"], look_name,
             env={"OCIO": looks})
    ctx.appear("ocio", "apply", cmf, work["linear"], *LOOK, "--quality", "exact", "-o",
               work["exact"])
    shown = []
    for k in ("linear", "baked", "exact"):
        shown.append(ctx.path(f"{stem}.{k}.png"))
        ctx.tool("oiiotool", work[k], "--colorconvert", "linear", "sRGB", "-d", "uint8", "-o",
                 shown[-1])
    shown.append(ctx.path(stem + ".delta.png"))
    d = ctx.appear("diff", work["baked"], work["exact"], "-o", shown[-1], "--scale", 2)
    return shown, d["delta_e00"]


def run(ctx):
    fruit = ctx.samples.need_folder("stamps/food/fruit/")
    cmf = ctx.path("fruit-som1.cmf")
    ctx.appear("manifold", "build", fruit, "--mask", "alpha", "--class", "fruit", "-o", cmf)
    looks = ctx.path("looks", "config.ocio")
    bake = ctx.appear("ocio", "bake", cmf, *LOOK, "--out-dir", os.path.dirname(looks))
    ctx.tool("ociocheck", "--iconfig", looks)
    look_name = bake["looks"][0]["look"]
    rows, records = [], []
    for name in PHOTOS:
        src = ctx.samples.path_of(name)
        if not src:
            continue
        shown, d = one_photo(ctx, src, cmf, looks, look_name)
        records.append({"photo": name, "mean": d["mean"], "max": d["max"]})
        rows.append([esc(name)] + [f'<img src="{esc(ctx.rel(p))}" width=160>' for p in shown] +
                    [f"{d['mean']:.3f} / {d['max']:.2f}"])
    shutil.rmtree(ctx.folder("work"))  # float intermediates
    if not rows:
        raise SectionSkipped("none of the fruit photographs is fetched")
    ctx.numbers = {"looks": bake["looks"], "photos": records}
    return ("<p>The fruit SOM curve as a PROJECT look (strength 0.7, radius 10 ΔE00): <code>appear "
            "ocio bake fruit-som1.cmf --strength 0.7 --radius 10 --out-dir looks/</code> writes a "
            f'CLF and a <a href="{esc(ctx.rel(looks))}">config.ocio</a> that the stock '
            "<code>ociocheck</code> accepts. Below, the stock <code>ocioconvert</code> applies the "
            "baked look; the exact look (<code>appear ocio apply --quality exact</code>, per "
            "pixel) is next to it, and the ΔE00 map between them runs from black (0) to pale "
            "yellow (≥ 2).</p>\n" +
            table(["photograph", "original", "stock ocioconvert (baked)", "exact", "ΔE00 map",
                   "mean / max ΔE00"], rows) + sweep_table(ctx))
