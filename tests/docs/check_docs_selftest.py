#!/usr/bin/env python3
"""check_docs.py fails on broken docs: in a folder of crafted docs, with a stand-in shadecheck
whose --help CLI11 prints, it reports each kind of problem at its file and line, exactly, and
nothing the docs write correctly; the same docs mended pass. Its TOML keys are checked against
this repository's parsers, as the docs' are.

Exit 0 on success, 1 on failure."""

import os
import re
import shutil
import subprocess
import sys
import tempfile
import textwrap

from docs_common import write

CHECKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_docs.py")

# A shadecheck with two subcommands, its --help as CLI11 prints it.
FAKE_BINARY = '''\
import sys

HELP = {
    (): """Usage: shadecheck [OPTIONS] [SUBCOMMAND]

Options:
  -h,--help                   Print this help message and exit
  --version                   Print the version

Subcommands:
  run                         Run the case suite
  grade                       Grade submission folders
""",
    ("run",): """Usage: shadecheck run [OPTIONS]

Options:
  -h,--help                   Print this help message and exit
  --filter GLOB ...           Only case ids matching this glob
  --ids Excludes: --json      Print the ids
  --no-cost{false}            Skip the cost
""",
    ("grade",): """Usage: shadecheck grade [OPTIONS] submissions...

Positionals:
  submissions TEXT ... REQUIRED

Options:
  -h,--help                   Print this help message and exit
  --filter GLOB ...           Only case ids matching this glob
  -j,--jobs INT:POSITIVE      Workers running at once
""",
}
print(HELP[tuple(a for a in sys.argv[1:] if a != "--help")])
'''

README = '''\
# Tool

See [the guide](docs/guide.md), [its setup](docs/guide.md#setup-steps) and
[a missing page](docs/missing.md). Files: `cases/one.toml`, `cases/*.toml`, `cases/NAME.toml`,
`harness/gone.cc`, `CMakeLists.txt`.

```sh
build/shadecheck run --filter 'a/*' --ids     # fine, and --json in a comment is not read
build/shadecheck run --jobs 2                 # grade's flag, not run's
build/shadecheck grade alice -j 2 --jobs 2 --no-cost
shadecheck --version; shadecheck --verbose
```
'''

GUIDE = '''\
# Guide

## Setup steps

## Setup steps

## `--filter GLOB`, *globs*

<a id="kept"></a>
Links: [twice](#setup-steps-1), [code](#--filter-glob-globs), [kept](#kept),
[gone](#setup), [back](../README.md#tool), [off](../README.md#nowhere), [web](https://x.org/a.md).
A note measured it (NUMERICS.md); [the readme](../README.md) says more, as does `other.md`.

```sh
build/shadecheck grade SUBMISSION... [--filter GLOB]...
                                     [-j N] [--timeout S]
```

`run --no-cost` and `run --strict`, and `build/shadecheck
grade x --filter y --bogus`.

| Option | Default | |
| --- | --- | --- |
| `--filter GLOB` | all | as `run --filter` |
| `-j N` | 1 | workers |
| `--no-feedback` | off | no such flag |

    $ shadecheck run --all

```toml
shader = "directional"
colour = [1, 0, 0, 1]
[camera]
fovy = 40
[model.speculr]
[model.light]
kind = "point"
[uniforms]
Anything = 1.0
[sweep]
"light.azimut" = [0, 90]
"material.shininess" = [8]
```

Its `[expect] pixel` and `[expect] pixels`.
'''

# What the checker must print for those docs: by file, line, then message.
EXPECTED = '''\
README.md:4: link 'docs/missing.md': no such file in the project
README.md:5: 'harness/gone.cc': no such file in the project
README.md:9: shell block: 'shadecheck run --jobs' is not an option of 'shadecheck run --help'
README.md:10: shell block: 'shadecheck grade --no-cost' is not an option of 'shadecheck grade --help'
README.md:11: shell block: 'shadecheck --verbose' is not an option of 'shadecheck --help'
docs/guide.md:11: link '#setup': no heading or <a id> 'setup' in docs/guide.md
docs/guide.md:11: link '../README.md#nowhere': no heading or <a id> 'nowhere' in README.md
docs/guide.md:12: 'NUMERICS.md': no such file in the project
docs/guide.md:12: 'other.md': no such file in the project
docs/guide.md:16: shell block: 'shadecheck grade --timeout' is not an option of 'shadecheck grade --help'
docs/guide.md:19: code span: 'shadecheck grade --bogus' is not an option of 'shadecheck grade --help'
docs/guide.md:19: code span: 'shadecheck run --strict' is not an option of 'shadecheck run --help'
docs/guide.md:26: option table: 'shadecheck grade --no-feedback' is not an option of 'shadecheck grade --help'
docs/guide.md:28: shell block: 'shadecheck run --all' is not an option of 'shadecheck run --help'
docs/guide.md:32: TOML key 'colour' of the top level: no parser of it takes that key (...)
docs/guide.md:34: TOML key 'fovy' of [camera]: no parser of it takes that key (...)
docs/guide.md:35: TOML key 'speculr' of [model]: no parser of it takes that key (...)
docs/guide.md:41: TOML key 'azimut' of [light]: no parser of it takes that key (...)
docs/guide.md:45: TOML key 'pixel' of [expect]: no parser of it takes that key (...)
'''


def mended(text):
    """The crafted docs with every problem put right."""
    for wrong, right in (("docs/missing.md", "docs/guide.md"),
                         ("harness/gone.cc", "cases/one.toml"),
                         ("run --jobs 2", "run --ids"),
                         (" --no-cost\n", "\n"),
                         ("--verbose", "--help"),
                         ("(#setup)", "(#setup-steps)"),
                         ("#nowhere", "#tool"),
                         (" (NUMERICS.md)", ""),
                         ("`other.md`", "`guide.md`"),
                         (" [--timeout S]", ""),
                         ("run --strict", "run --ids"),
                         (" --bogus", ""),
                         ("`--no-feedback`", "`--jobs N`"),
                         ("run --all", "run"),
                         ("colour =", "ambient ="),
                         ("fovy", "fov_y"),
                         ("speculr", "specular"),
                         ("azimut\"", "azimuth\""),
                         ("`[expect] pixel`", "`[expect] status`")):
        text = text.replace(wrong, right)
    return text


# The keys a TOML-key problem lists come from the parsers' sources and grow with them: compared
# as "(...)".
KEY_LIST = re.compile(r"(no parser of it takes that key) \([^)]*\)$", re.M)


def check(root, binary):
    run = subprocess.run([sys.executable, CHECKER, binary, "--root", root],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True, check=False)
    return run.returncode, KEY_LIST.sub(r"\1 (...)", run.stdout)


def main():
    root = tempfile.mkdtemp(prefix="shadecheck-docs-selftest-")
    try:
        binary = os.path.join(root, "bin", "shadecheck")
        write(root, "bin/shadecheck", "#!%s\n%s" % (sys.executable, FAKE_BINARY), executable=True)
        write(root, "cases/one.toml", "")
        write(root, "CMakeLists.txt", "")
        write(root, "README.md", README)
        write(root, "docs/guide.md", GUIDE)
        failures = []
        code, out = check(root, binary)
        if code != 1 or out != EXPECTED:
            failures.append("broken docs: exit %d (want 1), output:\n%s\nwanted:\n%s"
                            % (code, textwrap.indent(out, "  "), textwrap.indent(EXPECTED, "  ")))
        write(root, "README.md", mended(README))
        write(root, "docs/guide.md", mended(GUIDE))
        code, out = check(root, binary)
        if code != 0 or out:
            failures.append("mended docs: exit %d (want 0), output:\n%s"
                            % (code, textwrap.indent(out, "  ")))
    finally:
        shutil.rmtree(root)
    for failure in failures:
        print("FAIL: " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
