#!/usr/bin/env python3
"""Runs a set of shadecheck cases through shadecheck and through piglit's shader_runner.

Each case becomes a piglit .shader_test file (bench/piglit/README.md): the same GLSL stages, the
same uniform values and vertex data, the same GL_TRIANGLES draw, and `probe rgba` lines at pixels
where shadecheck's reference band is decided, expecting the reference's value. The script then
runs shadecheck on the cases (every pixel against its band), shader_runner once per file (piglit's
process isolation) and shader_runner on all files in one process (batched), checks that the
verdicts agree, and prints the time per case of each and the ratios. Python 3 standard library only.

    bench/piglit/compare.py                     # the sweep cases (*/sweep*), 16 probes each
    bench/piglit/compare.py --filter 'ambient/*' --probes 4
    bench/piglit/compare.py --convert-only --out DIR   # only write the .shader_test files
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHADER_RUNNER = "/usr/lib/x86_64-linux-gnu/piglit/bin/shader_runner"
INSTALL_LINE = "apt-get install -y --no-install-recommends piglit"
# The GLSL type shader_runner's [vertex data] header gives each mesh attribute.
ATTRIBUTE_TYPES = {"position": "vec4", "normal": "vec3", "color": "vec4"}
RESULT = re.compile(r'PIGLIT: \{"result": "(\w+)"')
STARTED = re.compile(r"^PIGLIT TEST: (\d+) - ", re.M)


def number(x):
    """A float written so that it reads back as the same float32."""
    return repr(float(x))


def glsl_version(source):
    match = re.search(r"^\s*#version\s+(\d+)", source, re.M)
    version = int(match.group(1)) if match else 110
    return "%d.%02d" % (version // 100, version % 100)


def shader_test(case):
    """The .shader_test text of one dumped case."""
    lines = ["# shadecheck case %s, written by bench/piglit/compare.py" % case["id"], "",
             "[require]", "GLSL >= %s" % glsl_version(case["vertex_source"]),
             "SIZE %d %d" % (case["width"], case["height"]), "",
             "[vertex shader]", case["vertex_source"].rstrip("\n"), "",
             "[fragment shader]", case["fragment_source"].rstrip("\n"), "", "[vertex data]"]
    attributes = case["attributes"]
    lines.append("  ".join("%s/float/%s" % (a["name"], ATTRIBUTE_TYPES[a["attribute"]])
                           for a in attributes))
    for vertex in case["vertices"]:
        lines.append("  ".join(" ".join(number(v) for v in vertex[a["attribute"]])
                               for a in attributes))
    lines += ["", "[test]", "clear color " + " ".join(number(c) for c in case["clear_color"]),
              "clear"]
    for uniform in case["uniforms"]:
        values = uniform["values"]
        text = " ".join(str(int(v)) if uniform["type"] == "int" else number(v) for v in values)
        lines.append("uniform %s %s %s" % (uniform["type"], uniform["name"], text))
    lines.append("draw arrays GL_TRIANGLES 0 %d" % len(case["vertices"]))
    for probe in case["probes"]:
        # The framebuffer is 8-bit: what it stores is the value clamped to [0, 1].
        rgba = [min(max(c, 0.0), 1.0) for c in probe["rgba"]]
        lines.append("probe rgba %d %d %s" % (probe["x"], probe["y"],
                                               " ".join("%.6f" % c for c in rgba)))
    return "\n".join(lines) + "\n"


def case_ids(shadecheck, pattern):
    """Ids of the suite's cases matching `pattern` that are expected to pass."""
    listing = subprocess.run([shadecheck, "list", "--json", "--filter", pattern], check=False,
                             capture_output=True, text=True)
    if listing.returncode != 0 and "no case matches" in listing.stderr:
        return []  # the caller says so
    if listing.returncode != 0:
        sys.exit(listing.stderr.strip())
    return [case["id"] for case in json.loads(listing.stdout) if case["expect"] == "pass"]


def dump(shadecheck, ids, probes):
    out = subprocess.run([shadecheck, "dump", "--probes", str(probes), *ids], check=True,
                         capture_output=True, text=True)
    return [json.loads(line) for line in out.stdout.splitlines() if line.strip()]


def file_name(case_id):
    return re.sub(r"[^A-Za-z0-9._-]", "_", case_id) + ".shader_test"


def piglit_env(cache_disabled):
    env = dict(os.environ, PIGLIT_PLATFORM="surfaceless_egl")
    if cache_disabled:
        env["MESA_SHADER_CACHE_DISABLE"] = "true"
    return env


def run_isolated(runner, files, env):
    """One shader_runner process per file: (verdict per file, seconds)."""
    verdicts = {}
    start = time.perf_counter()
    for path in files:
        out = subprocess.run([runner, path, "-auto", "-fbo"], capture_output=True, text=True,
                             env=env)
        match = RESULT.search(out.stdout)
        verdicts[path] = match.group(1) if match else "crash (exit %d)" % out.returncode
    return verdicts, time.perf_counter() - start


def run_batched(runner, files, env):
    """All files in one shader_runner process: (verdict per file, seconds).

    shader_runner runs the files in order, printing `PIGLIT TEST: N - name` as each starts, and
    stops at the first failing one with one overall result: the files before it passed, it
    failed, the files after it did not run."""
    start = time.perf_counter()
    out = subprocess.run([runner, *files, "-auto", "-fbo"], capture_output=True, text=True,
                         env=env)
    seconds = time.perf_counter() - start
    match = RESULT.search(out.stdout)
    overall = match.group(1) if match else "crash (exit %d)" % out.returncode
    started = [int(n) for n in STARTED.findall(out.stdout)]
    last = max(started) if started else 0
    verdicts = {}
    for number_, path in enumerate(files, start=1):
        if overall == "pass" or number_ < last:
            verdicts[path] = "pass"
        elif number_ == last:
            verdicts[path] = overall
        else:
            verdicts[path] = "not run"
    return verdicts, seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="build folder")
    parser.add_argument("--filter", default="*/sweep*", help="case id glob (default */sweep*)")
    parser.add_argument("--probes", type=int, default=16, help="probe pixels per case")
    parser.add_argument("--limit", type=int, default=0,
                        help="with --convert-only: at most this many cases (0: all)")
    parser.add_argument("--out", help="folder for the .shader_test files (default: temporary)")
    parser.add_argument("--convert-only", action="store_true", help="write the files and stop")
    parser.add_argument("--warm-cache", action="store_true",
                        help="keep Mesa's on-disk shader cache (default: disabled for both tools)")
    args = parser.parse_args()

    shadecheck = os.path.join(args.build, "shadecheck")
    if not os.access(shadecheck, os.X_OK):
        sys.exit("error: %s is missing; build first (scripts/run builds it)" % shadecheck)
    ids = case_ids(shadecheck, args.filter)
    cases = [c for c in dump(shadecheck, ids, args.probes) if not c["unsupported"]]
    if args.limit and not args.convert_only:
        sys.exit("error: --limit only goes with --convert-only (the timed runs take whole globs)")
    if args.limit:
        cases = cases[:args.limit]
    if not cases:
        sys.exit("error: no case matches --filter '%s' that one shader_test draw can express"
                 % args.filter)
    out = args.out or tempfile.mkdtemp(prefix="shadecheck-piglit-")
    os.makedirs(out, exist_ok=True)
    files = {}
    for case in cases:
        path = os.path.join(out, file_name(case["id"]))
        with open(path, "w") as f:
            f.write(shader_test(case))
        files[case["id"]] = path
    print("%d cases written to %s (%d probes each)" % (len(cases), out, args.probes))
    if args.convert_only:
        return 0

    runner = os.environ.get("PIGLIT_SHADER_RUNNER", SHADER_RUNNER)
    if not os.access(runner, os.X_OK):
        print("piglit's shader_runner is missing; install it with:\n  " + INSTALL_LINE,
              file=sys.stderr)
        return 2
    cache_disabled = not args.warm_cache
    env = piglit_env(cache_disabled)
    print("Mesa shader cache: %s for both tools" %
          ("disabled (MESA_SHADER_CACHE_DISABLE=true)" if cache_disabled else "enabled, warm"))
    if not cache_disabled:  # warm it: one untimed pass of each tool
        run_batched(runner, list(files.values()), env)
        subprocess.run([shadecheck, "run", "--filter", args.filter, "--report-dir",
                        tempfile.mkdtemp(prefix="shadecheck-warm-")], capture_output=True)

    # shadecheck: every pixel of every case against its band, one process for the whole set.
    report = tempfile.mkdtemp(prefix="shadecheck-report-")
    start = time.perf_counter()
    subprocess.run([shadecheck, "run", "--filter", args.filter, "--report-dir", report],
                   capture_output=True, text=True, env=env)
    ours_seconds = time.perf_counter() - start
    with open(os.path.join(report, "report.json")) as f:
        ours_verdicts = {c["id"]: c["status"] for c in json.load(f)["cases"]}
    ours_count = len(ours_verdicts)
    shutil.rmtree(report, ignore_errors=True)

    isolated, isolated_seconds = run_isolated(runner, list(files.values()), env)
    batched, batched_seconds = run_batched(runner, list(files.values()), env)

    disagree = 0
    for case_id, path in files.items():
        mine = ours_verdicts.get(case_id, "missing")
        theirs = {isolated.get(path, "missing"), batched.get(path, "missing")}
        if theirs != {mine}:
            disagree += 1
            print("DISAGREE %s: shadecheck %s, shader_runner isolated %s, batched %s" %
                  (case_id, mine, isolated.get(path, "missing"), batched.get(path, "missing")))
    n = len(files)
    per_ours = 1000.0 * ours_seconds / ours_count
    per_isolated = 1000.0 * isolated_seconds / n
    per_batched = 1000.0 * batched_seconds / n
    print("%-40s %6s %10s" % ("tool", "cases", "ms/case"))
    print("%-40s %6d %10.2f" % ("shadecheck run (every pixel, bands)", ours_count, per_ours))
    print("%-40s %6d %10.2f" % ("shader_runner, one process per test", n, per_isolated))
    print("%-40s %6d %10.2f" % ("shader_runner, all tests in one process", n, per_batched))
    print("ratio isolated / shadecheck: %.1fx; batched / shadecheck: %.2fx" %
          (per_isolated / per_ours, per_batched / per_ours))
    print("verdicts: %d of %d agree (shader_runner: %d probes per case, piglit's tolerance)"
          % (n - disagree, n, args.probes))
    if not args.out:
        shutil.rmtree(out, ignore_errors=True)
    return 1 if disagree else 0


if __name__ == "__main__":
    sys.exit(main())
