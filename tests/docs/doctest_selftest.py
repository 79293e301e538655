#!/usr/bin/env python3
"""doctest.py fails on docs that drifted: in a folder of crafted docs, with a stand-in
shadecheck, it reports a wrong output line, a wrong exit status, an unmarked shell block and a
skip without a reason, each at its file and line, exactly, and nothing the docs show correctly
(elided lines, other durations, the scratch folder's path); the same docs mended pass, and the
crafted repository is left as it was.

Exit 0 on success, 1 on failure."""

import os
import shutil
import subprocess
import sys
import tempfile
import textwrap

from docs_common import write

DOCTEST = os.path.join(os.path.dirname(os.path.abspath(__file__)), "doctest.py")

# A shadecheck that lists the files of cases/, and runs them in a time that changes every run.
FAKE_BINARY = '''\
import os, sys, time
args = sys.argv[1:]
cases = sorted(n[:-5] for n in os.listdir("cases") if n.endswith(".toml"))
if args[:1] == ["list"]:
    print("\\n".join(cases))
elif args[:1] == ["run"]:
    for case in cases:
        print("PASS  %s  (%.1f ms)" % (case, time.time() % 10))
    print("report: %s" % os.path.abspath("shadecheck-report"))
    print("%d passed in %.2f s (100.0%% of it rendering)" % (len(cases), time.time() % 7))
elif args[:1] == ["fail"]:
    print("error: no such case", file=sys.stderr)
    sys.exit(2)
'''

README = '''\
# Tool

<!-- doctest: run -->
```sh
build/shadecheck list
```

```
alpha
gamma
```

Added cases run too:

<!-- doctest: run -->
```sh
echo > cases/delta.toml
shadecheck run
```

```
...
PASS  gamma  (3.0 ms)
report: shadecheck-report
4 passed in 1.25 s (99.9% of it rendering)
```

```sh
build/shadecheck list --ids
```
'''

GUIDE = '''\
# Guide

<!-- doctest: run -->
```
$ build/shadecheck fail
error: no such case
[1]
$ build/shadecheck list
alpha
...
```

  <!-- doctest: skip () -->
  ```sh
  sudo make install
  ```

<!-- doctest: skip (installs, as root) -->
```sh
sudo make install
```
'''

# What doctest.py must print for those docs: in order of file and line.
EXPECTED = '''\
README.md:10: expected 'gamma', got 'beta'
README.md:28: a shell block without '<!-- doctest: run -->' or '<!-- doctest: skip (reason) -->' before it
docs/guide.md:7: exit status 2, the docs show 1; its last lines:
    error: no such case
docs/guide.md:14: marker 'skip ()': neither 'run' nor 'skip (reason)'
'''


def mended(text):
    """The crafted docs with every problem put right."""
    for wrong, right in (("gamma\n```", "beta\ngamma\n```"),
                         ("\n```sh\nbuild/shadecheck list --ids", "\n<!-- doctest: run -->\n```sh\n"
                                                                  "build/shadecheck list --ids"),
                         ("[1]", "[2]"),
                         ("skip ()", "skip (installs)")):
        text = text.replace(wrong, right)
    return text


def doctest(root, binary):
    run = subprocess.run([sys.executable, DOCTEST, binary, "--root", root],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                         universal_newlines=True, check=False)
    return run.returncode, run.stdout


def listing(root):
    return sorted(os.path.relpath(os.path.join(folder, name), root)
                  for folder, _, names in os.walk(root) for name in names)


def main():
    top = tempfile.mkdtemp(prefix="shadecheck-doctest-selftest-")
    try:
        binary = os.path.join(top, "bin", "shadecheck")
        write(top, "bin/shadecheck", "#!%s\n%s" % (sys.executable, FAKE_BINARY), executable=True)
        root = os.path.join(top, "repo")
        for case in ("alpha", "beta", "gamma"):
            write(root, "cases/%s.toml" % case, "")
        write(root, "README.md", README)
        write(root, "docs/guide.md", GUIDE)
        before = listing(root)
        failures = []
        code, out = doctest(root, binary)
        if code != 1 or out != EXPECTED:
            failures.append("drifted docs: exit %d (want 1), output:\n%s\nwanted:\n%s"
                            % (code, textwrap.indent(out, "  "), textwrap.indent(EXPECTED, "  ")))
        write(root, "README.md", mended(README))
        write(root, "docs/guide.md", mended(GUIDE))
        code, out = doctest(root, binary)
        if code != 0 or out:
            failures.append("mended docs: exit %d (want 0), output:\n%s"
                            % (code, textwrap.indent(out, "  ")))
        if listing(root) != before:
            failures.append("the blocks wrote into the repository: %s" % listing(root))
    finally:
        shutil.rmtree(top)
    for failure in failures:
        print("FAIL: " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
