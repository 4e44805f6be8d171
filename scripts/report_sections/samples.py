"""The real sample data: source package, version, licence, and thumbnails made by oiiotool."""

import os
import re
import shutil

from .context import CommandFailed, SectionSkipped
from .page import esc, figure, table, thumbs

IMAGE_KINDS = ("photo", "photo-rgba", "hdr-environment")
IMAGE_EXTENSIONS = (".png", ".jpg", ".jpeg", ".exr", ".hdr", ".tif", ".tiff")  # not licence texts


def thumbnail(ctx, f):
    """A PNG of at most 160 px by the stock oiiotool; HDR maps tone-mapped by x / (1 + x)."""
    dst = ctx.path("thumbs", f["package"], os.path.splitext(os.path.basename(f["relative"]))[0] +
                   ".png")
    size = re.search(r": +(\d+) x +(\d+),", ctx.tool("iinfo", f["path"]))
    w, h = int(size[1]), int(size[2])
    scale = min(1.0, 160 / max(w, h))
    args = [f["path"], "--resize", f"{max(1, round(w * scale))}x{max(1, round(h * scale))}"]
    if f["kind"] == "hdr-environment":
        args += ["--ch", "R,G,B", "--dup", "--addc", "1", "--div", "--colorconvert", "linear",
                 "sRGB"]
    ctx.tool("oiiotool", *args, "-d", "uint8", "-o", dst)
    return dst


def run(ctx):
    if not ctx.samples.fetched:
        raise SectionSkipped(f"no manifest in {ctx.samples.root}: run scripts/fetch-samples")
    per_thumbs = 4 if ctx.quick else 12
    by_package = {}
    for f in ctx.samples.files:
        by_package.setdefault(f["package"], []).append(f)
    rows, galleries, packages = [], "", []
    for pkg, files in sorted(by_package.items()):
        first = files[0]
        size = sum(f["bytes"] for f in files)
        licence = esc(first["licence"])
        if first.get("copyright"):
            dst = ctx.path("licences", pkg + ".txt")
            shutil.copyfile(os.path.join(ctx.samples.root, first["copyright"]), dst)
            licence = f'<a href="{esc(ctx.rel(dst))}">{licence}</a>'
        rows.append([esc(pkg), esc(first["version"]), licence, esc(first["kind"]), len(files),
                     f"{size / 1e6:.1f}"])
        packages.append({"package": pkg, "version": first["version"],
                         "licence": first["licence"], "files": len(files), "bytes": size})
        if first["kind"] not in IMAGE_KINDS:
            continue
        ctx.progress(f"thumbnails of {pkg}")
        images = [f for f in files if f["relative"].lower().endswith(IMAGE_EXTENSIONS)]
        shown = []
        for f in images[:per_thumbs]:
            name = esc(os.path.basename(f["relative"]))
            try:
                shown.append(figure(ctx.rel(thumbnail(ctx, f)), name, ""))
            except CommandFailed as e:  # one unreadable sample is shown as such, not fatal
                shown.append(f"<figure class=fail>{name}: {esc(e)}</figure>")
        galleries += f"<h3>{esc(pkg)}</h3>\n" + thumbs(shown)
    ctx.numbers = {"fetched": True, "root": ctx.samples.root, "packages": packages}
    return (f"<p>Real data from Debian packages, fetched by <code>scripts/fetch-samples</code> "
            f"into <code>{esc(ctx.samples.root)}</code> (never committed); checksums in its "
            "manifest.json.</p>\n" +
            table(["package", "version", "licence", "kind", "files", "MB"], rows, left=4) +
            galleries)
