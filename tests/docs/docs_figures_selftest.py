#!/usr/bin/env python3
"""scripts/docs-figures catches drifted figures: in a folder of crafted docs it reports a figure
whose text differs from what the code gives, at its file and line, exactly, and exits 1; a name of
no group exits 2; without --check it rewrites the drifted figure and leaves the rest of the file
as it was, after which --check passes. Uses the `list` group (the lecture suite's counts).

Usage: docs_figures_selftest.py BUILD_DIR. Exit 0 on success, 1 on failure."""

import json
import os
import subprocess
import sys
import tempfile

from docs_common import write

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIGURES = os.path.join(ROOT, "scripts", "docs-figures")


def figures(build, root, *flags):
    done = subprocess.run([sys.executable, FIGURES, "--build", build, "--root", root,
                           "--only", "list", *flags], capture_output=True, text=True)
    return done.returncode, done.stdout + done.stderr


def main():
    build = os.path.abspath(sys.argv[1])
    listed = subprocess.run([os.path.join(build, "shadecheck"), "list", "--json"], cwd=ROOT,
                            capture_output=True, text=True, check=True)
    cases = len(json.loads(listed.stdout))
    failures = []
    with tempfile.TemporaryDirectory() as root:
        write(root, "README.md", "# Tool\n")
        drifted = ("# Suite\n\nIt has <!-- figure list.cases -->%d<!-- /figure --> cases,\n"
                   "<!-- figure list.shaders -->10<!-- /figure --> shaders.\n")
        write(root, "docs/suite.md", drifted % (cases + 1))

        status, out = figures(build, root, "--check")
        expected = (f"docs/suite.md:3: figure list.cases says '{cases + 1}', the code gives "
                    f"'{cases}'\n")
        if status != 1 or out != expected:
            failures.append(f"a drifted count: exit {status}, printed {out!r}, not 1, {expected!r}")

        status, out = figures(build, root)
        with open(os.path.join(root, "docs", "suite.md"), encoding="utf-8") as f:
            mended = f.read()
        if status != 0 or mended != drifted % cases:
            failures.append(f"rewriting: exit {status} ({out!r}), the file reads {mended!r}")
        status, out = figures(build, root, "--check")
        if status != 0 or out:
            failures.append(f"after rewriting, --check: exit {status}, printed {out!r}")

        write(root, "docs/other.md", "<!-- figure nosuch.cases -->3<!-- /figure -->\n")
        status, out = figures(build, root, "--check")
        if status != 2 or "docs/other.md:1: figure nosuch.cases: no such group" not in out:
            failures.append(f"an unknown group: exit {status}, printed {out!r}")
    for failure in failures:
        print("FAIL:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
