"""Radiance caching (issue 18, thesis ch. 3): `appear render --method prc | ic | rc` on the glossy
Cornell box next to the one-bounce gather it approximates and the path tracer, each with its
CIEDE2000 map against the gather, the caches' timings and memory from the sidecars, and the
sweeps of scripts/bench (error against time, Fig. 3.4's per-pixel cost) where they are."""

import os
import shutil

from .context import SectionSkipped
from .page import esc, figure, number, table, thumbs


def scene_path(ctx, name):
    p = os.path.join(ctx.samples.root, "scenes", name)
    if not os.path.exists(p):
        raise SectionSkipped(f"the sample scene {name} is not there: run scripts/fetch-samples")
    return p


def run(ctx):
    scene = scene_path(ctx, "cornell_glossy.json")
    size = "160x160" if ctx.quick else "320x320"
    spp = "256" if ctx.quick else "1024"
    # The cache methods' direct term at 16 samples per pixel (their default is 4), so that the
    # maps show the caches' error more than the direct light's noise.
    direct = ["--spp", "16"]
    runs = [("gather (reference)", "gather", ["--spp", spp]),
            ("path tracer", "path", ["--spp", spp, "--bounces", "2"]),
            ("prc", "prc", direct), ("rc, order 8", "rc", direct + ["--sh-order", "8"]),
            ("rc, order 15", "rc", direct + ["--sh-order", "15"]), ("ic", "ic", direct)]
    frames = []
    for label, method, extra in runs:
        stem = label.split(" (")[0].replace(", order ", "").replace(" ", "_")
        exr = ctx.path(stem + ".exr")
        report = ctx.appear("render", scene, "--method", method, "--size", size, *extra,
                            "-o", exr)
        frames.append({"label": label, "method": method, "exr": exr,
                       "png": ctx.path(stem + ".png"),
                       "frame": report["images"][0]["frames"][0]})
    reference = frames[0]["exr"]
    pictures, rows, numbers = [], [], {}
    for f in frames:
        diff_png = ctx.path(os.path.splitext(os.path.basename(f["exr"]))[0] + "_de.png")
        d = ctx.appear("diff", f["exr"], reference, "-o", diff_png, "--scale", "5")
        de = d["delta_e00"]["mean"]
        pictures.append(figure(ctx.rel(f["png"]), esc(f["label"])))
        if f is not frames[0]:
            pictures.append(figure(ctx.rel(diff_png), esc(f"{f['label']}: ΔE00 vs the gather "
                                                          f"(mean {de:.2f}; white = 5)")))
        c = f["frame"].get("caches")
        s = f["frame"]["stats"]["seconds"]
        if c:
            cs = c["seconds"]
            rows.append([esc(f["label"]), number(s["render"]), c["count"], f"{c['width']}²",
                         number(cs["fill"]), number(cs["convolve"]), number(cs["shade"]),
                         number(c["bytes_per_cache"] / 1024), number(c["mean_caches_per_pixel"]),
                         c["pixels_without_cache"], c["negative_values_clamped"], number(de)])
        else:
            rows.append([esc(f["label"]), number(s["render"]), "", "", "", "", "", "", "", "",
                         "", number(de)])
        numbers[f["label"]] = {"mean_de00_vs_gather": de, "caches": c}
    sweeps = []
    if os.path.isdir(ctx.bench_dir):
        for name in sorted(os.listdir(ctx.bench_dir)):
            if name.startswith("radiance_") and name.endswith(".png"):
                dst = ctx.path(name)
                shutil.copyfile(os.path.join(ctx.bench_dir, name), dst)
                sweeps.append(figure(ctx.rel(dst), esc(os.path.splitext(name)[0]), "wide"))
    ctx.numbers = numbers
    sweep_html = ("<p>The sweeps of <code>tests/bench/sweep_radiance.cpp</code> (error beyond "
                  "the reference's noise against the per-pixel shading time; Fig. 3.4's cost "
                  "against directional detail; the images side by side: path tracer, gather, "
                  "prc, rc of order 15, ic):</p>\n" + "".join(sweeps)
                  if sweeps else "<p>No radiance sweeps in the bench results: run "
                  "<code>scripts/bench</code> (scripts/demo does).</p>\n")
    return ("<p>The Cornell box with a glossy floor (g = 80) and back wall (g = 200) by the "
            "cache methods (docs/radiance.md: the direct term at 16 samples per pixel plus one "
            "bounce from 4096 caches) "
            "next to the one-bounce gather they approximate and the path tracer, each with its "
            "CIEDE2000 map against the gather (pixel filters differ at the light's edge: the "
            "path tracer jitters, the others shoot through pixel centres).</p>\n" +
            thumbs(pictures) +
            "<p>Seconds: <em>render</em> is the reference's whole frame, or the cache methods' "
            "direct term; their caches' stages follow (the map width is the plan's: 64² for "
            "this scene's g = 200).</p>\n" +
            table(["frame", "render s", "caches", "map", "fill s", "convolve s", "shade s",
                   "KiB / cache", "caches / pixel", "no cache", "clamped",
                   "mean ΔE00 vs gather"], rows) +
            sweep_html)
