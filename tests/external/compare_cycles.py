#!/usr/bin/env python3
"""appear's path tracer against Blender's Cycles on the sample scenes (issue 17, point 5).

For each scene: `appear scene export`, then both renderers at 16, 64, 256, ... samples per pixel
and at a converged count, the same resolution and bounce limit, Cycles' biasing defaults off
(cycles_render.py). Measured, with the tools a user has (idiff, oiiotool, appear diff):
- each render's relative RMSE (RMS error over pixels and channels / the reference's mean) against
  the *other* renderer's converged image and against its own, and its seconds;
- the bias between the converged images: their relative RMSE squared less what their noise
  accounts for (each renderer's noise at N from its N/4 and N images: E|I_N/4 - I_N|² is
  (4 + 1) times the variance at N), square-rooted;
- mean CIEDE2000 of the display images (linear -> sRGB, clamped), converged against converged.
Writes OUT/cycles.csv (one row per render), OUT/cycles.json (the summary per scene) and
OUT/cycles.svg (relative RMSE against the other's converged image vs spp, log-log).

Usage: compare_cycles.py --appear BIN --samples DIR --out DIR [--quick] [--blender blender]
"""

import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = [  # name, scene file under samples/scenes, size, reflections
    ("cornell_box", "cornell_box.json", (128, 128), 8),
    ("bunny_glossy_floor", "bunny_glossy_floor.json", (160, 120), 8),
    ("bunny_sunset", "bunny_sunset.json", (160, 120), 8),  # the environment map's mapping
    ("spider_forest", "spider_forest.json", (160, 120), 8),  # textures, under a panorama
]


def run(argv, **kw):
    r = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    if r.returncode != 0:
        raise SystemExit(f"compare_cycles: {' '.join(argv)} failed:\n{r.stdout[-3000:]}")
    return r.stdout


def rgb_only(exr, out):
    """The beauty of an EXR (appear's has AOV layers) as a plain RGB EXR."""
    run(["oiiotool", exr, "--ch", "R,G,B", "-d", "float", "-o", out])
    return out


def display(exr, out):
    run(["oiiotool", exr, "--ch", "R,G,B", "--colorconvert", "linear", "sRGB", "-d", "uint8",
         "-o", out])
    return out


def mean_of(exr):
    text = run(["oiiotool", exr, "--printstats"])
    avg = re.search(r"Stats Avg: ([-0-9.e ]+)", text).group(1).split()
    return sum(float(v) for v in avg) / len(avg)


def rms(a, b):
    text = subprocess.run(["idiff", "-v", "-fail", "1e30", "-warn", "1e30", a, b],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
    m = re.search(r"RMS error = ([-0-9.e+]+)", text)
    if not m:
        raise SystemExit(f"compare_cycles: idiff {a} {b}: {text}")
    return float(m.group(1))


def mean_de00(appear, a_png, b_png):
    out = run([appear, "diff", a_png, b_png, "--json"])
    return json.loads(out[out.index("{"):])["delta_e00"]["mean"]


def render_appear(appear, scene, out, spp, size, bounces):
    run([appear, "--quiet", "render", scene, "--method", "path", "--spp", str(spp), "--size",
         f"{size[0]}x{size[1]}", "--bounces", str(bounces), "-o", out])
    stats = json.load(open(os.path.splitext(out)[0] + ".json"))["stats"]
    return stats["seconds"]["render"]


def render_cycles(blender, scene, out, spp, size, bounces, seed=0):
    text = run([blender, "-b", "--factory-startup", "--python", os.path.join(HERE, "cycles_render.py"),
                "--", scene, out, "--spp", str(spp), "--size", f"{size[0]}x{size[1]}",
                "--bounces", str(bounces), "--seed", str(seed)])
    # Blender's own render time (its start-up and scene import left out, as appear's BVH is).
    times = re.findall(r"\| Time:(\d+):(\d+\.\d+) .*Sample (\d+)/(\d+)", text)
    last = [t for t in times if t[2] == t[3]]
    if not last:
        raise SystemExit(f"compare_cycles: no render time in Blender's output:\n{text[-2000:]}")
    return 60 * int(last[-1][0]) + float(last[-1][1])


def noise(low, high):
    """The variance (absolute, per pixel-channel) of the high-count image from a quarter-count one."""
    return rms(low, high) ** 2 / 5.0


def svg_plot(series, title):
    """Log-log lines: series is {label: [(spp, error)]}."""
    w, h, m = 560, 320, 50
    pts = [p for s in series.values() for p in s if p[1] > 0]
    if not pts:
        return ""
    xs = [math.log10(p[0]) for p in pts]
    ys = [math.log10(p[1]) for p in pts]
    x0, x1 = min(xs), max(xs) + 1e-9
    y0, y1 = min(ys) - 0.1, max(ys) + 0.1
    sx = lambda v: m + (math.log10(v) - x0) / (x1 - x0) * (w - 2 * m)  # noqa: E731
    sy = lambda v: h - m + (y0 - math.log10(v)) / (y1 - y0) * (h - 2 * m)  # noqa: E731
    colours = ["#c0392b", "#2e86c1", "#27ae60", "#8e44ad"]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
           'font-family="sans-serif" font-size="11">',
           f'<text x="{w / 2}" y="16" text-anchor="middle">{title}</text>',
           f'<line x1="{m}" y1="{h - m}" x2="{w - m}" y2="{h - m}" stroke="black"/>',
           f'<line x1="{m}" y1="{m}" x2="{m}" y2="{h - m}" stroke="black"/>',
           f'<text x="{w / 2}" y="{h - 12}" text-anchor="middle">samples per pixel (log)</text>',
           f'<text x="14" y="{h / 2}" transform="rotate(-90 14 {h / 2})" text-anchor="middle">'
           'relative RMSE (log)</text>']
    for spp in sorted({p[0] for p in pts}):
        out.append(f'<text x="{sx(spp):.1f}" y="{h - m + 14}" text-anchor="middle">{spp}</text>')
    for e in (0.01, 0.03, 0.1, 0.3, 1.0):
        if y0 <= math.log10(e) <= y1:
            out.append(f'<text x="{m - 4}" y="{sy(e) + 4:.1f}" text-anchor="end">{e:g}</text>')
    for k, (label, s) in enumerate(series.items()):
        c = colours[k % len(colours)]
        line = " ".join(f"{sx(x):.1f},{sy(y):.1f}" for x, y in s if y > 0)
        out.append(f'<polyline fill="none" stroke="{c}" stroke-width="2" points="{line}"/>')
        out.append(f'<text x="{w - m + 4}" y="{m + 14 * k}" fill="{c}">{label}</text>')
    out.append("</svg>")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--appear", required=True)
    ap.add_argument("--samples", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--quick", action="store_true", help="16..256 spp, converged at 1024")
    ap.add_argument("--blender", default=shutil.which("blender") or "blender")
    a = ap.parse_args()
    counts = [16, 64, 256] if a.quick else [16, 64, 256, 1024]
    converged = 1024 if a.quick else 4096
    os.makedirs(a.out, exist_ok=True)
    rows, summary = [], {}
    for name, file, size, bounces in SCENES:
        scene = os.path.join(a.samples, "scenes", file)
        if not os.path.exists(scene):
            raise SystemExit(f"compare_cycles: {scene} not fetched (scripts/fetch-samples)")
        d = os.path.join(a.out, name)
        os.makedirs(d, exist_ok=True)
        run([a.appear, "scene", "export", scene, "-o", os.path.join(d, "scene.obj")])
        exported = os.path.join(d, "scene.json")
        images = {}
        for spp in counts + [converged]:
            print(f"compare_cycles: {name}: {spp} spp", file=sys.stderr, flush=True)
            for who in ("appear", "cycles"):
                exr = os.path.join(d, f"{who}_{spp}.exr")
                t0 = time.monotonic()
                if who == "appear":
                    seconds = render_appear(a.appear, exported, exr, spp, size, bounces)
                    rgb = rgb_only(exr, os.path.join(d, f"{who}_{spp}_rgb.exr"))
                else:
                    seconds = render_cycles(a.blender, exported, exr, spp, size, bounces)
                    rgb = exr
                images[(who, spp)] = (rgb, seconds, time.monotonic() - t0)
        ref = {who: images[(who, converged)][0] for who in ("appear", "cycles")}
        mean = {who: mean_of(ref[who]) for who in ref}
        for (who, spp), (rgb, seconds, wall) in sorted(images.items()):
            other = "cycles" if who == "appear" else "appear"
            rows.append({"scene": name, "renderer": who, "spp": spp,
                         "render_seconds": round(seconds, 3), "wall_seconds": round(wall, 3),
                         "rel_rmse_vs_other_converged": rms(rgb, ref[other]) / mean[other],
                         "rel_rmse_vs_own_converged": (rms(rgb, ref[who]) / mean[who]
                                                       if spp != converged else 0.0)})
        quarter = converged // 4
        var = {who: noise(images[(who, quarter)][0], ref[who]) for who in ref}
        d2 = rms(ref["appear"], ref["cycles"]) ** 2
        bias = math.sqrt(max(0.0, d2 - var["appear"] - var["cycles"])) / mean["cycles"]
        pngs = {who: display(ref[who], os.path.join(d, f"{who}_{converged}.png")) for who in ref}
        summary[name] = {
            "size": f"{size[0]}x{size[1]}", "reflections": bounces, "converged_spp": converged,
            "mean_radiance": mean,
            "rel_rmse_converged": math.sqrt(d2) / mean["cycles"],
            "noise_rel_rmse_converged": {w: math.sqrt(v) / mean[w] for w, v in var.items()},
            "bias_rel_rmse": bias,
            "mean_relative_difference": (mean["appear"] - mean["cycles"]) / mean["cycles"],
            "mean_de00_display": mean_de00(a.appear, pngs["appear"], pngs["cycles"]),
            "seconds_converged": {w: images[(w, converged)][1] for w in ref},
        }
    with open(os.path.join(a.out, "cycles.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        wr.writeheader()
        wr.writerows(rows)
    with open(os.path.join(a.out, "cycles.json"), "w") as f:
        json.dump({"date": time.strftime("%Y-%m-%d"), "machine": os.uname().nodename,
                   "cpus": os.cpu_count(), "scenes": summary}, f, indent=2)
    series = {}
    for r in rows:
        if r["spp"] in counts:
            series.setdefault(f"{r['scene']} {r['renderer']}", []).append(
                (r["spp"], r["rel_rmse_vs_other_converged"]))
    with open(os.path.join(a.out, "cycles.svg"), "w") as f:
        f.write(svg_plot(series, "each renderer against the other's converged image"))
    for name, s in summary.items():
        print(f"compare_cycles: {name}: bias {s['bias_rel_rmse']:.4f} (relative RMSE of the "
              f"converged images {s['rel_rmse_converged']:.4f}, their noise "
              f"{s['noise_rel_rmse_converged']['appear']:.4f} / "
              f"{s['noise_rel_rmse_converged']['cycles']:.4f}), mean "
              f"{100 * s['mean_relative_difference']:+.2f}%, mean dE00 "
              f"{s['mean_de00_display']:.3f}")


if __name__ == "__main__":
    main()
