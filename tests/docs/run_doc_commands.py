#!/usr/bin/env python3
"""Runs every command of README.md and docs/*.md on the samples, so examples cannot rot.

A command is a line of a fenced shell block (``` or ```sh / bash / shell) or an example in the
README's verb table (its last column). Commands run in document order, README first, in one
sandbox folder where the names the examples use (photo.exr, fruit/, shots/, masks/ ...) are made
from the samples beforehand; `appear` is the built binary. A command that needs an opt-in tier
(a setup script, blender, a Slurm cluster, a display, a long render) carries a tag the runner
honours instead of running it: `# tier: NAME` at the end of the line, or `tier=NAME` in the
fence's info string; the summary says how many were skipped and why.

Usage: run_doc_commands.py --appear BIN --samples DIR --work DIR [--source DIR]
Exit status: 0 when every untagged command exits 0, 1 otherwise (each failure shown).
"""

import argparse
import glob
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import time

TOOLS = ("appear", "ocioconvert", "oiiotool", "ociocheck", "idiff", "iinfo", "OCIO=", "scripts/",
         "sbatch", "blender", "cmake", "cpack", "apt-get", "c++", "export", ". ")
FENCE = re.compile(r"^```([^\n`]*)\n(.*?)^```", re.S | re.M)
TAG = re.compile(r"#\s*tier:\s*(\S+)")


def commands_of(path):
    """(line, tier or None) in document order."""
    text = open(path, encoding="utf-8").read()
    found = []  # (where, order within it, line, tier)
    for m in FENCE.finditer(text):
        info = m.group(1).strip()
        words = info.split()
        if words and words[0] not in ("sh", "bash", "shell"):
            continue  # another language (cpp, json, text)
        fence_tier = next((w.split("=", 1)[1] for w in words if w.startswith("tier=")), None)
        for k, line in enumerate(m.group(2).splitlines()):
            line = line.strip()
            if not line or line.startswith("#") or not line.startswith(TOOLS):
                continue
            tag = TAG.search(line)
            found.append((m.start(), k, line, tag.group(1) if tag else fence_tier))
    if os.path.basename(path) == "README.md":
        # The verb table: | `verb` | what it does | `example` |
        for m in re.finditer(r"^\|[^\n]*\| `(appear [^`]+)` \|\s*$", text, re.M):
            found.append((m.start(), 0, m.group(1), None))
    return [(line, tier) for _, _, line, tier in sorted(found)]


def sh(cmd, cwd, env):
    return subprocess.run(cmd, shell=True, cwd=cwd, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, timeout=600)


def find_sample(samples, name):
    for root, _, files in os.walk(samples):
        if name in files:
            return os.path.join(root, name)
    raise SystemExit(f"doc commands: sample {name} not found under {samples} "
                     "(run scripts/fetch-samples)")


def make_fixtures(work, samples, env):
    """The files and folders the examples name, made from the samples."""
    fruit_dir = os.path.dirname(find_sample(samples, "apple_red.png"))
    fish_dir = os.path.dirname(find_sample(samples, "stripedfish.png"))
    env_dir = os.path.dirname(find_sample(samples, "night.exr"))
    fruits = sorted(glob.glob(os.path.join(fruit_dir, "*.png")))

    def run(cmd):
        r = sh(cmd, work, env)
        if r.returncode != 0:
            raise SystemExit(f"doc commands: making the fixtures failed: {cmd}\n{r.stdout}")

    q = shlex.quote
    for d in ("fruit", "photos", "shots", "fruit-photos", "fish", "masks", "studio"):
        os.makedirs(os.path.join(work, d), exist_ok=True)
    for f in fruits[:8]:
        shutil.copy(f, os.path.join(work, "fruit"))
    for f in fruits[8:14]:
        shutil.copy(f, os.path.join(work, "fruit-photos"))
    # Photographs on a plain background (the tuxpaint stamps over a neutral grey), small.
    for f in fruits[14:18]:
        name = os.path.splitext(os.path.basename(f))[0]
        run(f"oiiotool {q(f)} --resize 160x160 --pattern constant:color=0.55,0.55,0.5,1 160x160 4 "
            f"--over --ch R,G,B -o shots/{name}.png")
        run(f"oiiotool {q(f)} --resize 160x160 --ch A,A,A -d uint8 -o masks/{name}.png")
        shutil.copy(os.path.join(work, "shots", name + ".png"), os.path.join(work, "photos"))
    for f in sorted(glob.glob(os.path.join(fish_dir, "*.png")))[:7]:
        shutil.copy(f, os.path.join(work, "fish"))
    apple = find_sample(samples, "apple_red.png")
    run(f"oiiotool {q(apple)} --resize 200x200 --pattern constant:color=0.6,0.6,0.6,1 200x200 4 "
        "--over --ch R,G,B -o before.png")
    run("oiiotool before.png --mulc 1,0.95,0.9 -o after.png")
    shutil.copy(apple, os.path.join(work, "apple.png"))
    run(f"oiiotool {q(apple)} --resize 200x0 --colorconvert sRGB linear -d half -o photo.exr")
    bowl = [f for f in fruits if "orange" in f][0]
    run(f"oiiotool {q(bowl)} --resize 200x0 -o bowl.png")
    for name, src in (("night.exr", "night.exr"), ("day.exr", "courtyard.exr")):
        run(f"oiiotool {q(os.path.join(env_dir, src))} --resize 256x128 -o {name}")
    run("appear manifold build fruit/ --class apples --dim 1 -o apples.cmf")
    run("appear manifold histogram fruit/ -o all.cmh")
    run("appear manifold build shots/ --class skin --dim 1 --mask none -o skin.cmf")
    run("appear ocio bake apples.cmf --out-dir studio-source && cp studio-source/* studio/")
    # A fish in a larger photograph (on a sea gradient), its mask, and a red stroke across it.
    fish = find_sample(samples, "coraltrout.png")
    run(f"oiiotool {q(fish)} --resize 180x0 -o fish-small.png")
    size = re.search(r"(\d+) x +(\d+)", sh("iinfo fish-small.png", work, env).stdout)
    w, h = int(size.group(1)), int(size.group(2))
    run("oiiotool fish-small.png --origin +60+50 "
        "--pattern fill:top=0.1,0.3,0.5,1:bottom=0.05,0.15,0.3,1 320x240 4 --over --ch R,G,B "
        "-d uint8 -o reef.jpg")
    run("oiiotool --pattern constant:color=0 320x240 1 fish-small.png --ch A --origin +60+50 "
        "--add -d uint8 -o fish-mask.png")
    with open(os.path.join(work, "red.json"), "w") as f:
        json.dump({"strokes": [{"colour": [0.78, 0.24, 0.16], "width": 10, "opacity": 1,
                                "points": [[60 + 0.3 * w, 50 + 0.5 * h],
                                           [60 + 0.6 * w, 50 + 0.5 * h]]}]}, f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--appear", required=True, help="the built appear binary")
    ap.add_argument("--samples", required=True, help="the fetched samples folder")
    ap.add_argument("--work", required=True, help="an empty sandbox folder")
    ap.add_argument("--source", default=os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__)))), help="the source tree (README.md, docs/)")
    a = ap.parse_args()
    bin_dir = os.path.join(a.work, ".bin")
    os.makedirs(bin_dir, exist_ok=True)
    os.symlink(os.path.abspath(a.appear), os.path.join(bin_dir, "appear"))
    env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ["PATH"])
    env.pop("OCIO", None)  # a command that needs OCIO= must say so
    make_fixtures(a.work, a.samples, env)
    spectra = os.path.dirname(find_sample(a.samples, "sur_vrhel.mat"))
    docs = [os.path.join(a.source, "README.md")] + sorted(
        glob.glob(os.path.join(a.source, "docs", "*.md")))
    ran, failed, skipped = 0, [], {}
    for doc in docs:
        for line, tier in commands_of(doc):
            where = os.path.relpath(doc, a.source)
            if tier:
                skipped.setdefault(tier, []).append(f"{where}: {line}")
                continue
            cmd = TAG.sub("", line).replace(".../PsychColorimetricMatFiles", shlex.quote(spectra))
            cmd = cmd.replace("~/.cache/appear/samples", shlex.quote(a.samples))
            started = time.monotonic()
            r = sh(cmd, a.work, env)
            ran += 1
            status = "ok" if r.returncode == 0 else f"FAILED (exit {r.returncode})"
            # The time taken, so that a slow example is seen before it times the test out.
            print(f"{status}: {where}: {line} ({time.monotonic() - started:.1f} s)")
            if r.returncode != 0:
                failed.append(f"{where}: {line}\n{r.stdout[-2000:]}")
    for f in failed:
        print(f"\nFAILED: {f}", file=sys.stderr)
    why = ", ".join(f"{len(v)} need tier '{k}'" for k, v in sorted(skipped.items()))
    print(f"doc commands: {ran} run, {ran - len(failed)} passed, {len(failed)} failed, "
          f"{sum(len(v) for v in skipped.values())} skipped" + (f" ({why})" if why else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
