#!/usr/bin/env python3
"""bench/piglit/compare.py writes a valid .shader_test for a case; with piglit installed,
shader_runner passes it, and fails it once a probe expects another colour.

Exit 0 on success, 1 on failure, 77 (ctest's skip) when piglit's shader_runner is missing."""

import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(
    __file__)))))
SKIP = 77
PROBES = 4
OUT = tempfile.mkdtemp(prefix="shadecheck-piglit-test-")


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    build = sys.argv[1]
    out = OUT
    subprocess.run([sys.executable, os.path.join(ROOT, "bench", "piglit", "compare.py"),
                    "--build", build, "--convert-only", "--filter", "ambient/sweep*",
                    "--limit", "1", "--probes", str(PROBES), "--out", out], check=True)
    files = [os.path.join(out, f) for f in os.listdir(out) if f.endswith(".shader_test")]
    if len(files) != 1:
        fail("expected one .shader_test in %s, found %d" % (out, len(files)))
    with open(files[0]) as f:
        text = f.read()
    sections = re.findall(r"^\[([a-z ]+)\]$", text, re.M)
    if sections != ["require", "vertex shader", "fragment shader", "vertex data", "test"]:
        fail("sections %s" % sections)
    data = text.split("[vertex data]\n")[1].split("\n\n")[0].splitlines()
    header, rows = data[0].split(), data[1:]
    if header != ["VertexColor/float/vec4", "VertexPosition/float/vec4"]:
        fail("vertex data header %s" % header)
    if any(len(row.split()) != 8 for row in rows):
        fail("a vertex data row without 8 values")
    draw = re.search(r"^draw arrays GL_TRIANGLES 0 (\d+)$", text, re.M)
    if not draw or int(draw.group(1)) != len(rows) or len(rows) % 3 != 0:
        fail("the draw does not cover the %d vertex rows in triangles" % len(rows))
    for uniform in ("uniform mat4 MVPMatrix ", "uniform vec4 Ambient "):
        if uniform not in text:
            fail("no '%s' line" % uniform.strip())
    probes = re.findall(r"^probe rgba \d+ \d+ [0-9.]+ [0-9.]+ [0-9.]+ [0-9.]+$", text, re.M)
    if len(probes) != PROBES:
        fail("%d probe lines, expected %d" % (len(probes), PROBES))

    runner = os.environ.get("PIGLIT_SHADER_RUNNER",
                            "/usr/lib/x86_64-linux-gnu/piglit/bin/shader_runner")
    if not os.access(runner, os.X_OK):
        print("SKIP: piglit's shader_runner is not installed (%s); the file was checked only as "
              "text. Install it: apt-get install -y --no-install-recommends piglit" % runner)
        return SKIP
    env = dict(os.environ, PIGLIT_PLATFORM="surfaceless_egl", MESA_SHADER_CACHE_DISABLE="true")
    ran = subprocess.run([runner, files[0], "-auto", "-fbo"], capture_output=True, text=True,
                         env=env)
    if '"result": "pass"' not in ran.stdout:
        fail("shader_runner did not pass the file:\n" + ran.stdout + ran.stderr)
    # The same file with its first probe expecting a colour half a unit off must fail.
    first = probes[0].split()
    wrong = " ".join(first[:4] + ["%.6f" % ((float(first[4]) + 0.5) % 1.0)] + first[5:])
    with open(files[0], "w") as f:
        f.write(text.replace(probes[0], wrong, 1))
    ran = subprocess.run([runner, files[0], "-auto", "-fbo"], capture_output=True, text=True,
                         env=env)
    if '"result": "fail"' not in ran.stdout:
        fail("shader_runner did not fail a wrong probe:\n" + ran.stdout)
    print("PASS: %s is a valid shader_test; shader_runner passes it and fails a wrong probe"
          % os.path.basename(files[0]))
    return 0


if __name__ == "__main__":
    code = main()
    shutil.rmtree(OUT, ignore_errors=True)
    sys.exit(code)
