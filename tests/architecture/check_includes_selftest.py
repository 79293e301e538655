#!/usr/bin/env python3
"""check_includes.py's own test: a small tree of libraries, clean and then with each kind of
include that points out of its floor, each of which the checker must report."""
import pathlib
import subprocess
import sys
import tempfile

CHECKER = pathlib.Path(__file__).with_name("check_includes.py")

CMAKE = {
    "core/CMakeLists.txt": "shadecheck_module(shadecheck_core ${CMAKE_CURRENT_SOURCE_DIR})\n",
    "reference/CMakeLists.txt": (
        "shadecheck_module(shadecheck_reference ${CMAKE_CURRENT_SOURCE_DIR})\n"
        "target_link_libraries(shadecheck_reference PUBLIC shadecheck_core glm::glm)\n"),
    "harness/CMakeLists.txt": (
        "# io is below every room that reads files\n"
        "shadecheck_module(shadecheck_io io)\n"
        "target_link_libraries(shadecheck_io PUBLIC shadecheck_core)\n"
        "shadecheck_module(shadecheck_cases cases)\n"
        "target_link_libraries(shadecheck_cases PUBLIC shadecheck_reference\n"
        "                                       PRIVATE shadecheck_io)\n"
        "shadecheck_module(shadecheck_runner runner)\n"
        "target_link_libraries(shadecheck_runner PUBLIC shadecheck_cases)\n"
        "add_executable(shadecheck ${cli_sources})\n"
        "target_link_libraries(shadecheck PRIVATE shadecheck_runner)\n"),
}

CLEAN = {
    "core/result.h": "#pragma once\n",
    "reference/rasterizer.h": '#include "core/result.h"\n',
    "reference/rasterizer.cc": '#include "reference/raster/setup.h"\n',
    "reference/raster/setup.h": '#include "reference/image.h"\n',
    "reference/image.h": "#pragma once\n",
    "harness/io/file_reader.h": '#include "core/result.h"\n',
    "harness/cases/suite.h": '#include "reference/image.h"\n#include <vector>\n',
    "harness/cases/suite.cc": '#include "harness/io/file_reader.h"\n',  # a PRIVATE link, in a source
    "harness/runner/runner.h": '#include "harness/cases/suite.h"\n',
    "harness/cli/options.h": '#include "harness/runner/runner.h"\n',
    "harness/cli/main.cc": '#include "harness/cli/options.h"\n#include "CLI/CLI.hpp"\n',
}

# Each: a file given a bad include, and a piece of what the checker must say of it.
BROKEN = [
    ("harness/cases/suite.h", '#include "harness/io/file_reader.h"\n',
     "harness/cases/suite.h:1: includes harness/io/file_reader.h (shadecheck_io), which "
     "shadecheck_cases does not link for its headers"),
    ("reference/image.h", '#include "harness/cases/suite.h"\n',
     "reference/image.h:1: includes harness/cases/suite.h (shadecheck_cases), which "
     "shadecheck_reference does not link"),
    ("harness/runner/runner.cc", '#include "harness/io/file_reader.h"\n',
     "harness/runner/runner.cc:1: includes harness/io/file_reader.h (shadecheck_io), which "
     "shadecheck_runner does not link for its sources"),
    ("harness/runner/runner.cc", '#include "reference/raster/setup.h"\n',
     "includes reference/raster/setup.h, internal to reference/"),
    ("reference/raster/setup.h", '#include "reference/rasterizer.h"\n',
     "includes reference/rasterizer.h, the rasteriser that uses it"),
    ("harness/stray/thing.h", "#pragma once\n", "harness/stray/thing.h: in no library's folder"),
]


def write(root, files):
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


def run(root):
    return subprocess.run([sys.executable, str(CHECKER), "--root", str(root)],
                          capture_output=True, text=True, check=False)


def main():
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp) / "clean"
        write(root, {**CMAKE, **CLEAN})
        clean = run(root)
        if clean.returncode != 0:
            failures.append("the clean tree failed:\n" + clean.stdout + clean.stderr)
        for i, (name, text, expected) in enumerate(BROKEN):
            root = pathlib.Path(tmp) / f"broken{i}"
            write(root, {**CMAKE, **CLEAN, name: text})
            broken = run(root)
            if broken.returncode != 1 or expected not in broken.stdout:
                failures.append(f"{name} with {text.strip()!r}: expected exit 1 and {expected!r}, "
                                f"got exit {broken.returncode}:\n{broken.stdout}{broken.stderr}")
    for failure in failures:
        print(failure)
    print(f"check_includes_selftest: {len(BROKEN) + 1 - len(failures)} of {len(BROKEN) + 1} "
          "trees judged as expected")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
