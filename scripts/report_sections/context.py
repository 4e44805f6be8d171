"""What a section works with: its own folder, the shipped binaries, the samples, the sweeps.

Every command a section runs is appended to its commands.sh, so a reader can rerun exactly what
produced a figure.
"""

import json
import os
import shlex
import shutil
import subprocess
import sys


class SectionSkipped(Exception):
    """A section cannot run here (data or a tool missing); the message says what to do."""


class CommandFailed(Exception):
    """A command a section ran failed; the message names it and quotes its error output."""


class Samples:
    """The files scripts/fetch-samples wrote, from its manifest.json."""

    def __init__(self, folder):
        self.root = folder
        self.files = []
        path = os.path.join(folder, "manifest.json")
        if not os.path.exists(path):
            return
        with open(path) as f:
            manifest = json.load(f)
        self.root = manifest.get("root", folder)
        for entry in manifest["files"]:
            entry = dict(entry)
            entry["relative"] = entry["file"]
            entry["path"] = os.path.join(self.root, entry["file"])
            self.files.append(entry)

    @property
    def fetched(self):
        return bool(self.files)

    def path_of(self, name):
        """The absolute path of the first file with this file name, or ""."""
        for f in self.files:
            if os.path.basename(f["relative"]) == name:
                return f["path"]
        return ""

    def folder_of(self, needle):
        """The folder of the first file whose relative path contains `needle`, or ""."""
        for f in self.files:
            if needle in f["relative"]:
                return os.path.dirname(f["path"])
        return ""

    def need(self, name):
        p = self.path_of(name)
        if not p:
            raise SectionSkipped(f"sample {name} not fetched: run scripts/fetch-samples")
        return p

    def need_folder(self, needle):
        p = self.folder_of(needle)
        if not p:
            raise SectionSkipped(f"samples under {needle} not fetched: run scripts/fetch-samples")
        return p


class Context:
    def __init__(self, report_dir, build_dir, samples, bench_dir, quick):
        self.report_dir = report_dir
        self.build_dir = build_dir
        self.samples = samples
        self.bench_dir = bench_dir
        self.quick = quick
        self.name = ""
        self.dir = report_dir
        self.numbers = {}

    def for_section(self, name):
        """A context whose folder is <report>/<name> (emptied first) and whose numbers are new."""
        c = Context(self.report_dir, self.build_dir, self.samples, self.bench_dir, self.quick)
        c.name = name
        c.dir = os.path.join(self.report_dir, name)
        shutil.rmtree(c.dir, ignore_errors=True)
        os.makedirs(c.dir)
        with open(os.path.join(c.dir, "commands.sh"), "w") as f:
            f.write(f"# The commands the report's {name} section ran, in order.\n")
        return c

    def path(self, *parts):
        """A path in the section's folder (sub-folders created)."""
        p = os.path.join(self.dir, *parts)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        return p

    def folder(self, *parts):
        """A sub-folder of the section's folder, created."""
        p = os.path.join(self.dir, *parts)
        os.makedirs(p, exist_ok=True)
        return p

    def rel(self, path):
        """A path of the section's folder as the report's index.html links it."""
        return os.path.relpath(path, self.report_dir)

    def binary(self, relative):
        p = os.path.join(self.build_dir, relative)
        if not os.access(p, os.X_OK):
            raise SectionSkipped(f"{p} is not built: run scripts/build")
        return p

    def run(self, argv, env=None, accept=(0,)):
        """Runs a command; returns its stdout. Raises CommandFailed with its stderr unless its exit
        status is in `accept`."""
        with open(os.path.join(self.dir, "commands.sh"), "a") as f:
            prefix = "".join(f"{k}={shlex.quote(v)} " for k, v in (env or {}).items())
            f.write(prefix + shlex.join(argv) + "\n")
        full_env = dict(os.environ, **(env or {}))
        p = subprocess.run(argv, capture_output=True, text=True, env=full_env)
        if p.returncode not in accept:
            err = (p.stderr or p.stdout).strip().splitlines()
            raise CommandFailed(f"{shlex.join(argv)} exited {p.returncode}: " +
                                " / ".join(err[-3:]))
        return p.stdout

    def appear(self, *args, json_out=True):
        """Runs a verb of the shipped `appear`; with json_out, adds --json and parses stdout."""
        argv = [self.binary("plugins/cli/appear"), *map(str, args)]
        if json_out:
            return json.loads(self.run(argv + ["--json"]))
        return self.run(argv)

    def tool(self, name, *args, env=None):
        """Runs a stock host tool (oiiotool, ocioconvert...)."""
        exe = shutil.which(name)
        if not exe:
            raise SectionSkipped(f"{name} is not installed: run scripts/deps")
        return self.run([exe, *map(str, args)], env=env)

    def progress(self, text):
        print(f"report: {self.name}: {text}", file=sys.stderr, flush=True)
