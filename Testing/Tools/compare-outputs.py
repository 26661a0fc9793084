# SPDX-License-Identifier: BSD-3-Clause
"""Every output of the CLI's commands over a set of models, as a manifest of hashes.

A refactoring that must not change behaviour runs this once with the binary
before and once with the binary after, and diffs the two manifests:

  python3 Testing/Tools/compare-outputs.py --urbanlens OLD/bin/urbanlens \
      --out /tmp/before MODEL...
  python3 Testing/Tools/compare-outputs.py --urbanlens NEW/bin/urbanlens \
      --out /tmp/after MODEL...
  diff /tmp/before/manifest.txt /tmp/after/manifest.txt

Each command's stdout, stderr and exit code count as outputs, as does every
file it writes. JSON (on stdout or in files) is compared without the keys that
hold timings, which differ from run to run by nature. Paths are relative to
the output folder, so that two folders compare equal. The models are given
by the same paths in both runs (their paths appear in messages).
"""
import argparse
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys

TIMING_KEY = re.compile(r"(^timings?(_ms)?$|_ms$|_s$|^elapsed|^seconds$|^fps$)")


def strip_timings(value):
    if isinstance(value, dict):
        return {k: strip_timings(v) for k, v in value.items() if not TIMING_KEY.search(k)}
    if isinstance(value, list):
        return [strip_timings(v) for v in value]
    return value


def normalised(data, name):
    """JSON without its timings (one document or one a line); anything else as is."""
    if not (name.endswith(".json") or name.endswith(".stdout") or name.endswith(".stderr")):
        return data
    text = data.decode("utf-8", "replace")
    try:
        return json.dumps(strip_timings(json.loads(text)), sort_keys=True).encode()
    except ValueError:
        pass
    lines = []
    for line in text.splitlines():
        try:
            lines.append(json.dumps(strip_timings(json.loads(line)), sort_keys=True))
        except ValueError:
            lines.append(line)
    return "\n".join(lines).encode()


def run(binary, args, out, tag):
    proc = subprocess.run([binary] + args, cwd=out, capture_output=True, timeout=1800)
    with open(os.path.join(out, tag + ".stdout"), "wb") as f:
        f.write(proc.stdout)
    with open(os.path.join(out, tag + ".stderr"), "wb") as f:
        f.write(proc.stderr)
    with open(os.path.join(out, tag + ".rc"), "w") as f:
        f.write("%d\n" % proc.returncode)
    return proc


def first_building(binary, model, out, tag):
    proc = run(binary, ["info", model, "--json", "--keep-going"], out, tag)
    try:
        return json.loads(proc.stdout)["buildings"][0]["id"]
    except (ValueError, KeyError, IndexError):
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--urbanlens", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--commands", default="info,panorama,city,solar,export")
    parser.add_argument("models", nargs="+")
    a = parser.parse_args()
    binary = os.path.abspath(a.urbanlens)
    commands = set(a.commands.split(","))
    if os.path.exists(a.out):
        shutil.rmtree(a.out)
    os.makedirs(a.out)
    models = [os.path.abspath(m) for m in a.models]
    for model in models:
        m = re.sub(r"[^A-Za-z0-9_.-]", "_", os.path.basename(model))
        out = a.out
        jobs = []
        if "info" in commands:
            jobs += [
                ("info-" + m, ["info", model]),
                ("info-json-" + m, ["info", model, "--json"]),
                ("info-facades-" + m, ["info", model, "--facades", "--json", "--keep-going"]),
            ]
        if "panorama" in commands:
            jobs += [
                ("pano-" + m, ["panorama", model, "--all", "-o", "pano-" + m, "--json", "--keep-going", "--max-size", "1024"]),
                ("gbuf-" + m, ["panorama", model, "--all", "-o", "gbuf-" + m, "--gbuffer", "gbuf-exr-" + m, "--json", "--keep-going", "--max-size", "512"]),
                ("edges-" + m, ["panorama", model, "--all", "-o", "edges-" + m, "--style", "edges", "--json", "--keep-going", "--max-size", "512"]),
            ]
        if "export" in commands:
            jobs += [
                ("export-vtp-" + m, ["export", model, "-o", "export-" + m + ".vtp", "--keep-going"]),
                ("export-vtm-" + m, ["export", model, "-o", "export-" + m + ".vtm", "--keep-going"]),
            ]
        if "solar" in commands:
            jobs += [("solar-" + m, ["solar", model, "-o", "solar-" + m, "--json", "--resolution", "2", "--step", "120"])]
        for tag, args in jobs:
            run(binary, args, out, tag)
        if "city" in commands:
            focus = first_building(binary, model, out, "city-id-" + m)
            args = ["city", model, "-o", "city-" + m + ".png", "--json", "--keep-going", "--size", "640x480"]
            if focus:
                args += ["--focus", focus]
            run(binary, args, out, "city-" + m)
        print("done", os.path.basename(model), flush=True)
    rows = []
    for root, _, files in os.walk(a.out):
        for name in files:
            path = os.path.join(root, name)
            rel = os.path.relpath(path, a.out)
            if rel == "manifest.txt":
                continue
            with open(path, "rb") as f:
                data = normalised(f.read(), name)
            rows.append("%s %s" % (hashlib.sha256(data).hexdigest(), rel))
    rows.sort(key=lambda r: r.split(" ", 1)[1])
    with open(os.path.join(a.out, "manifest.txt"), "w") as f:
        f.write("\n".join(rows) + "\n")
    print("%d files in %s" % (len(rows), os.path.join(a.out, "manifest.txt")))


if __name__ == "__main__":
    sys.exit(main())
