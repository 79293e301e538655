#!/usr/bin/env python3
"""The docs' shell blocks run as shown. In README.md and docs/*.md a shell block is a fenced
block tagged sh, bash, shell or console, or an untagged (or text) one whose first line starts
with '$ '. Each must have, on the line before its fence, one of (README.md, "Shell blocks in the
docs" has the convention):

  <!-- doctest: run -->            run it, in a scratch copy of the project
  <!-- doctest: skip (REASON) -->  do not, because REASON

A run sh block is one script; an untagged or text block right after it (only blank lines
between) is what it prints. A '$ ' block is a session: each '$ ' line a command (with its '> '
continuation lines), the lines below it what that command prints. In shown output a line '...'
stands for any number of lines, and a last line '[N]' is the exit status N (not shown: 0). Both
sides are compared after normalising the scratch folder's path and durations.

Usage: doctest.py SHADECHECK_BINARY [--root DIR] [--only FILE[:LINE]] [--actual]
  DIR: the repository, default this file's; it is copied, never written.
  --actual prints each run block's normalised output, to mend a sample with.
Prints each problem as FILE:LINE: what differs; exit 0 without problems, 1 with, 2 on bad usage.
"""

import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

from docs_common import docs_of

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

SHELL_TAGS = ("sh", "bash", "shell", "console")
OUTPUT_TAGS = ("", "text")
FENCE = re.compile(r"^( *)(`{3,}|~{3,})[ \t]*([^`\s]*)")
MARKER = re.compile(r"^\s*<!--\s*doctest:\s*(.*?)\s*-->\s*$")
SKIP = re.compile(r"^skip\s*\((.+)\)$")
STATUS = re.compile(r"^\[(\d+)\]$")
ELLIPSIS = "..."
# Seconds a block may take before it counts as hung (a block the docs run should take a few).
BLOCK_TIMEOUT = 120
# Top-level folders not copied into the scratch copy: version control, and build output
# (build, build-release, ...).
NOT_COPIED = re.compile(r"^(?:\.git|build.*)$")
# Variables that would change what a command runs (a shard, a suite), unset for every block.
RUN_VARIABLES = ("SHADECHECK_SUITE", "SHADECHECK_TOTAL_SHARDS", "SLURM_ARRAY_TASK_ID",
                 "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_STEP",
                 "JOB_COMPLETION_INDEX", "GTEST_SHARD_INDEX", "GTEST_TOTAL_SHARDS")
# Run-to-run noise, made the same on both sides: a duration (12.3 ms, 4 s, 1.5 min), and a
# share written on a line that has a duration (a profile's "3.9%" of the time).
DURATION = re.compile(r"(?<![\w.])\d+(?:\.\d+)?(?: ?)(ms|s|min|µs|us)\b")
SHARE = re.compile(r"(?<![\w.])\d+(?:\.\d+)?%")
# Between a command's output and the next, in the script a block becomes.
SEPARATOR = "\x1edoctest-status"


class Block:
    """A fenced block: where it is, its tag, its lines, and the marker before it."""

    def __init__(self, path, line, indent, tag, body, marker):
        self.path = path  # the doc, relative to the root
        self.line = line  # of the opening fence, from 1
        self.indent = indent
        self.tag = tag
        self.body = body  # its lines, the fence's indentation removed
        self.marker = marker  # the marker's text ("run", "skip (...)"), or None
        self.output = None  # a run sh block's output block

    def is_session(self):
        first = next((l for l in self.body if l.strip()), "")
        return self.tag in OUTPUT_TAGS + ("console",) and first.startswith("$ ")

    def is_shell(self):
        return self.tag in SHELL_TAGS or self.is_session()

    def where(self, index=0):
        """FILE:LINE of the block's body line index (0: its first line)."""
        return "%s:%d" % (self.path, self.line + 1 + index)


def blocks_of(root, path):
    """The fenced blocks of a Markdown file, in order, each with its marker and, for an sh
    block, the output block following it."""
    with open(os.path.join(root, path), encoding="utf-8") as f:
        lines = f.read().split("\n")
    blocks, i = [], 0
    while i < len(lines):
        match = FENCE.match(lines[i])
        if not match:
            i += 1
            continue
        indent, fence, tag = len(match.group(1)), match.group(2), match.group(3).lower()
        j = i + 1
        while j < len(lines):
            close = re.match(r"^ *(`{3,}|~{3,})\s*$", lines[j])
            if close and close.group(1)[0] == fence[0] and len(close.group(1)) >= len(fence):
                break
            j += 1
        previous = i - 1
        while previous >= 0 and not lines[previous].strip():
            previous -= 1
        marker = MARKER.match(lines[previous]) if previous >= 0 else None
        body = [l[indent:] if l[:indent].strip() == "" else l.lstrip() for l in lines[i + 1:j]]
        block = Block(path, i + 1, indent, tag, body, marker.group(1) if marker else None)
        if blocks and blocks[-1].tag in SHELL_TAGS and not blocks[-1].is_session() \
                and blocks[-1].end == previous and tag in OUTPUT_TAGS and not block.is_session():
            blocks[-1].output = block
        else:
            blocks.append(block)
        block.end = j  # the closing fence's index
        i = j + 1
    return blocks


def normalise_line(line, scratch=None):
    """line with the scratch folder's path and durations made the same for every run."""
    if scratch:
        line = line.replace(scratch + "/", "").replace(scratch, ".")
    if DURATION.search(line):
        line = SHARE.sub("N%", DURATION.sub(lambda m: "N " + m.group(1), line))
    return line.rstrip()


def normalise(text, scratch):
    return [normalise_line(line, scratch) for line in text.split("\n")]


class Step:
    """One command of a block (an sh block's whole script, or a session's '$ ' line) and the
    output shown for it: (doc line, text) pairs, the status line removed."""

    def __init__(self, where, script, shown):
        self.where = where
        self.script = script
        self.status = 0
        self.status_where = where
        if shown and STATUS.match(shown[-1][1].strip()):
            self.status = int(STATUS.match(shown[-1][1].strip()).group(1))
            self.status_where = shown[-1][0]
            shown = shown[:-1]
        self.shown = shown  # None: not compared


def steps_of(block):
    if not block.is_session():
        shown = None
        if block.output is not None:
            shown = [(block.output.where(k), line) for k, line in enumerate(block.output.body)]
        return [Step(block.where(), "\n".join(block.body), shown)]
    steps = []
    for k, line in enumerate(block.body):
        if line.startswith("$ "):
            steps.append([block.where(k), [line[2:]], []])
        elif line.startswith("> ") and steps and not steps[-1][2]:
            steps[-1][1].append(line[2:])
        elif steps:
            steps[-1][2].append((block.where(k), line))
    return [Step(where, "\n".join(script), shown) for where, script, shown in steps]


def matched_lines(segment, actual, start):
    """How many of segment's lines the actual lines from start repeat, in a row."""
    count = 0
    while count < len(segment) and start + count < len(actual) \
            and actual[start + count] == segment[count][1]:
        count += 1
    return count


def first_difference(shown, actual):
    """None if the shown lines (with '...' lines) match the actual ones, else (where, expected,
    got): the first shown line that cannot be matched and the actual line in its place (expected
    None: the output goes on with got; got None: the output ended)."""
    while shown and not shown[-1][1].strip():
        shown = shown[:-1]
    while actual and not actual[-1]:
        actual = actual[:-1]
    segments, current = [], []
    for where, text in shown:
        if text.strip() == ELLIPSIS:
            segments.append(current)
            current = []
        else:
            current.append((where, normalise_line(text)))
    segments.append(current)
    # The first segment starts the output, the last ends it, those between float in order.
    at = 0
    for n, segment in enumerate(segments):
        first, last = n == 0, n == len(segments) - 1
        if not segment:
            continue
        if first:
            starts = [0]
        else:
            starts = list(range(at, len(actual) - len(segment) + 1)) or [at]
            if last and len(actual) - len(segment) >= at:
                end = len(actual) - len(segment)
                starts = [end] + [s for s in starts if s != end]
        best = None  # (lines matched, start) of the closest miss
        for start in starts:
            count = matched_lines(segment, actual, start)
            if count == len(segment) and (not last or start + count == len(actual)):
                at = start + count
                break
            if best is None or count > best[0]:
                best = (count, start)
        else:
            count, start = best
            if count == len(segment):  # all shown, then more
                return segment[-1][0], None, actual[start + count]
            got = actual[start + count] if start + count < len(actual) else None
            return segment[count][0], segment[count][1], got
    return None


class Runner:
    """Runs the run blocks of the docs in scratch copies of the project."""

    def __init__(self, root, binary, show_actual):
        self.root = root
        self.binary = os.path.abspath(binary)
        self.show_actual = show_actual
        self.problems = []  # (FILE:LINE, message)
        self.scratch_top = tempfile.mkdtemp(prefix="shadecheck-doctest-")
        self.binary_copy = None
        self.counts = {"run": 0, "skip": 0}

    def close(self):
        shutil.rmtree(self.scratch_top, ignore_errors=True)

    def link_binary(self, folder):
        """The binary under test as folder/shadecheck: a hard link or a copy, not a symbolic
        link, since the binary finds its suite beside its own real path."""
        target = os.path.join(folder, "shadecheck")
        for source in (self.binary, self.binary_copy):
            if source:
                try:
                    os.link(source, target)
                    return
                except OSError:
                    pass
        self.binary_copy = os.path.join(self.scratch_top, "shadecheck")
        shutil.copy2(self.binary, self.binary_copy)
        os.link(self.binary_copy, target)

    def scratch(self, doc):
        """A fresh copy of the project for doc's blocks, the binary as its build/shadecheck and
        as an installed shadecheck whose suite is the copy (share/shadecheck)."""
        repo = os.path.join(self.scratch_top, re.sub(r"\W", "_", doc))
        top = os.path.normpath(self.root)
        shutil.copytree(self.root, repo, symlinks=True, ignore=lambda folder, names: [
            n for n in names if os.path.normpath(folder) == top and NOT_COPIED.match(n)])
        os.makedirs(os.path.join(repo, "build"))
        self.link_binary(os.path.join(repo, "build"))
        os.makedirs(os.path.join(repo, "share"))
        os.symlink("..", os.path.join(repo, "share", "shadecheck"))
        return os.path.realpath(repo)

    def environment(self, repo):
        env = {k: v for k, v in os.environ.items() if k not in RUN_VARIABLES}
        env["PATH"] = os.path.join(repo, "build") + os.pathsep + env.get("PATH", "")
        env["HOME"] = os.path.join(repo, "home")  # nothing lands in the real one
        return env

    def run(self, block, repo):
        steps = steps_of(block)
        script = ["exec 2>&1"]
        for step in steps:
            # Each command in a subshell, stopping at its first failure as a reader would.
            script += ["(set -e", step.script, ")", "printf '\\n%s %%d\\n' $?" % SEPARATOR]
        started = time.monotonic()
        # In a session of its own, so that a block that hangs is ended with all it started.
        shell = subprocess.Popen(["bash", "-c", "\n".join(script)], cwd=repo,
                                 env=self.environment(repo), stdout=subprocess.PIPE,
                                 stdin=subprocess.DEVNULL, start_new_session=True)
        try:
            out, _ = shell.communicate(timeout=BLOCK_TIMEOUT)
        except subprocess.TimeoutExpired:
            os.killpg(shell.pid, signal.SIGKILL)
            shell.communicate()
            self.problems.append((block.where(), "did not finish in %d s" % BLOCK_TIMEOUT))
            return
        out = out.decode("utf-8", "replace")
        if self.show_actual:
            print("%s: %.1f s" % (block.where(), time.monotonic() - started))
        parts = re.split(r"\n?\n%s (\d+)\n" % SEPARATOR, out)
        outputs = parts[0:-1:2]
        statuses = [int(s) for s in parts[1::2]]
        if len(statuses) != len(steps):
            self.problems.append((block.where(), "the shell stopped early (exit %d):\n%s"
                                  % (shell.returncode, out)))
            return
        for step, output, status in zip(steps, outputs, statuses):
            actual = normalise(output, repo)
            if self.show_actual:
                print("%s: $ %s\n%s\n[%d]\n" % (step.where, step.script, "\n".join(actual),
                                               status))
            if step.shown is not None:
                difference = first_difference(step.shown, actual)
                if difference:
                    where, expected, got = difference
                    if expected is None:
                        message = "the output goes on past what is shown: %r" % got
                    elif got is None:
                        message = "expected %r, the output ended" % expected
                    else:
                        message = "expected %r, got %r" % (expected, got)
                    self.problems.append((where, message))
            if status != step.status:
                tail = "\n".join("    " + l for l in actual[-5:])
                self.problems.append((step.status_where if step.status else step.where,
                                      "exit status %d, the docs show %d; its last lines:\n%s"
                                      % (status, step.status, tail)))

    def check(self, doc, only_line=None):
        repo = None
        for block in blocks_of(self.root, doc):
            if not block.is_shell():
                continue
            if only_line is not None and block.line != only_line:
                continue
            if block.marker is None:
                self.problems.append(("%s:%d" % (doc, block.line),
                                      "a shell block without '<!-- doctest: run -->' or "
                                      "'<!-- doctest: skip (reason) -->' before it"))
                continue
            skip = SKIP.match(block.marker)
            if skip and skip.group(1).strip():
                self.counts["skip"] += 1
                continue
            if block.marker != "run":
                self.problems.append(("%s:%d" % (doc, block.line),
                                      "marker '%s': neither 'run' nor 'skip (reason)'"
                                      % block.marker))
                continue
            self.counts["run"] += 1
            if repo is None:
                repo = self.scratch(doc)  # the doc's blocks share it, in order
            self.run(block, repo)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("binary", help="the shadecheck binary the blocks' commands run")
    parser.add_argument("--root", default=ROOT, help="the repository (default: this file's)")
    parser.add_argument("--only", help="only this doc (FILE), or its block at FILE:LINE")
    parser.add_argument("--actual", action="store_true", help="print each command's output")
    args = parser.parse_args(argv)
    if not os.access(args.binary, os.X_OK):
        print("error: %s is not an executable" % args.binary, file=sys.stderr)
        return 2
    root = os.path.realpath(args.root)
    docs, only_line = docs_of(root), None
    if args.only:
        name, _, line = args.only.partition(":")
        docs, only_line = [name], int(line) if line else None
    runner = Runner(root, args.binary, args.actual)
    started = time.monotonic()
    try:
        for doc in docs:
            runner.check(doc, only_line)
    finally:
        runner.close()
    for where, message in runner.problems:
        print("%s: %s" % (where, message))
    sys.stdout.flush()
    print("doctest: %d blocks run, %d skipped, %d problems, %.1f s"
          % (runner.counts["run"], runner.counts["skip"], len(runner.problems),
             time.monotonic() - started), file=sys.stderr)
    return 1 if runner.problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
