#!/usr/bin/env python3
"""Checks that no #include points up a floor or across to a room the includer does not link.

The floors are the libraries the CMakeLists declare (shadecheck_module(NAME DIR)) and the links
between them (target_link_libraries). A file of library M may include:
  - a header of M itself;
  - from a header of M: a header of a library M links PUBLIC, or one those link PUBLIC, and so on
    (what M's users see through M's headers);
  - from a source of M: also a header of a library M links PRIVATE, and what that one links PUBLIC
    (the executable's headers too: nothing outside it includes them).
The rasteriser's internals (reference/raster/) are included only from reference/, and never
include reference/rasterizer.h, the rasteriser that uses them.

Usage: check_includes.py --root ROOT    Exit 0 when every include keeps to these, 1 otherwise,
each offending include printed as FILE:LINE: what is wrong.
"""
import argparse
import pathlib
import re
import sys

CMAKE_FILES = ["core/CMakeLists.txt", "reference/CMakeLists.txt", "harness/CMakeLists.txt"]
SOURCE_FOLDERS = ["core", "reference", "harness"]
INTERNAL = ("reference/raster/", "reference/")  # (internal folder, the only folder that includes it)
EXECUTABLE = "shadecheck"  # its headers have no users outside it: they see what its sources see
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def statements(text, command):
    """The argument lists of every `command(...)` in CMake text, comments removed."""
    text = re.sub(r"#[^\n]*", "", text)
    for match in re.finditer(r"\b" + command + r"\s*\(([^)]*)\)", text):
        yield match.group(1).split()


def read_libraries(root):
    """Each library's folder (relative to root) and its PUBLIC and PRIVATE shadecheck_ links."""
    folders, public, private = {}, {}, {}
    for cmake in CMAKE_FILES:
        path = root / cmake
        here = pathlib.PurePosixPath(cmake).parent
        text = path.read_text()
        for args in statements(text, "shadecheck_module"):
            name, folder = args[0], args[1]
            folders[name] = str(here) if folder == "${CMAKE_CURRENT_SOURCE_DIR}" else str(here / folder)
        for args in statements(text, "add_executable"):
            if args[0] == EXECUTABLE:
                folders[EXECUTABLE] = str(here / "cli")
        for args in statements(text, "target_link_libraries"):
            target, scope = args[0], "PUBLIC"
            for item in args[1:]:
                if item in ("PUBLIC", "PRIVATE", "INTERFACE"):
                    scope = item
                elif item.startswith("shadecheck_"):
                    (private if scope == "PRIVATE" else public).setdefault(target, set()).add(item)
    return folders, public, private


def public_closure(name, public, seen=None):
    seen = set() if seen is None else seen
    if name in seen:
        return seen
    seen.add(name)
    for dep in public.get(name, ()):
        public_closure(dep, public, seen)
    return seen


def library_of(path, folders):
    """The library whose folder holds `path` (the longest folder that is a prefix), or None."""
    best = None
    for name, folder in folders.items():
        if path.startswith(folder + "/") and (best is None or len(folder) > len(folders[best])):
            best = name
    return best


def check(root):
    folders, public, private = read_libraries(root)
    problems = []
    for top in SOURCE_FOLDERS:
        for file in sorted((root / top).rglob("*")):
            if file.suffix not in (".h", ".cc", ".inc"):
                continue
            relative = file.relative_to(root).as_posix()
            owner = library_of(relative, folders)
            if owner is None:
                problems.append(f"{relative}: in no library's folder")
                continue
            visible = public_closure(owner, public)
            if file.suffix == ".cc" or owner == EXECUTABLE:
                for dep in private.get(owner, ()):
                    visible |= public_closure(dep, public)
            for number, line in enumerate(file.read_text(errors="replace").splitlines(), 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                included = match.group(1)
                target = library_of(included, folders)
                if target is None:
                    continue  # a generated or third-party header
                where = f"{relative}:{number}"
                internal, only_from = INTERNAL
                if included.startswith(internal):
                    if not relative.startswith(only_from):
                        problems.append(f"{where}: includes {included}, internal to {only_from}")
                if relative.startswith(internal) and included == "reference/rasterizer.h":
                    problems.append(f"{where}: includes {included}, the rasteriser that uses it")
                if target not in visible:
                    kind = "its headers" if file.suffix == ".h" and owner != EXECUTABLE else "its sources"
                    problems.append(
                        f"{where}: includes {included} ({target}), which {owner} does not link "
                        f"for {kind}")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", required=True, type=pathlib.Path)
    args = parser.parse_args()
    problems = check(args.root.resolve())
    for problem in problems:
        print(problem)
    if problems:
        print(f"check_includes: {len(problems)} include(s) out of their floor", file=sys.stderr)
        return 1
    print("check_includes: every include keeps to the libraries' links")
    return 0


if __name__ == "__main__":
    sys.exit(main())
