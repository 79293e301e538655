#!/usr/bin/env python3
"""The docs' links and names resolve. In README.md and docs/*.md each of these is a problem:

- a relative Markdown link or image whose file does not exist (relative to the linking file), or
  whose #anchor is neither a heading of the target (as GitHub makes its id) nor an <a id|name>;
- a project path named in backticks (under a top-level folder, a top-level file, or a NAME.md in
  prose or backticks) that does not exist;
- a flag of `shadecheck SUBCOMMAND ...` (in a shell block, an inline code span, or an option table)
  that `shadecheck SUBCOMMAND --help` does not list;
- a key of a TOML block (```toml), or of a code span `[table] key` or `key = ...`, that no parser
  of its table takes: the keys are read from the parsers' own key lists (KEY_LISTS below) in this
  repository's sources, so a key renamed or removed in the code is caught in the docs.

Usage: check_docs.py SHADECHECK_BINARY [--root DIR]  (DIR: the repository, default this file's)
Prints each problem as FILE:LINE: what is wrong; exit 0 without problems, 1 with, 2 on bad usage.
"""

import argparse
import os
import re
import subprocess
import sys
from collections import Counter

from docs_common import docs_of

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# A backticked path is checked when it starts with one of these folders (build/ is output, not
# the repository's) or is one of these top-level files.
TOP_FOLDERS = ("harness", "reference", "core", "tests", "cases", "shaders", "docs", "scripts",
               "bench", "examples", "cmake")
TOP_FILES = ("README.md", "CMakeLists.txt", "CMakePresets.json", ".clang-format", "LICENSE")
# Tokens ending a command on its line: a shell operator or the start of a comment.
COMMAND_ENDS = (";", "&&", "||", "|", "#")
# Option tables: a table whose first header cell is one of these lists one command's flags.
OPTION_HEADERS = ("option", "options", "flag", "flags")

# The parsers' key lists, by the TOML table whose keys they are ("" the top level of a file); each
# list is a C++ array of string literals or of constants, `NAME[] = {...}` or `NAME = {...}`, in
# the file named. A table has the keys of every list of it (a case file's [model] and a binding's
# are both [model]). Tables whose keys are names of one's own (uniforms, case ids, options) are
# FREE_TABLES; a [sweep]'s keys are dotted paths of other tables' keys.
CASE, BINDING, MODEL = ("harness/cases/case_file.cc", "harness/cases/binding.cc",
                        "harness/cases/model_table.cc")
KEY_LISTS = {
    "": [(CASE, "kTopKeys"), (BINDING, "kBindingKeys"), ("harness/grade/rubric.cc", "kOwnKeys"),
         ("harness/grade/student_view.h", "kStudentViewTables"),
         ("harness/cases/expectations.cc", "kTopKeys")],
    "image": [(CASE, "kImageKeys")], "camera": [(CASE, "kCameraKeys")],
    "model": [(CASE, "kModelKeys"), (MODEL, "kModelKeys")], "object.model": [(CASE, "kModelKeys")],
    "quad": [(CASE, "kQuadKeys")], "object.quad": [(CASE, "kQuadKeys")],
    "object": [(CASE, "kObjectKeys")], "light": [(CASE, "kLightKeys")],
    "material": [(CASE, "kMaterialKeys")], "depth": [(CASE, "kDepthKeys")],
    "raster": [(CASE, "kRasterKeys")], "expect": [(CASE, "kExpectKeys")],
    "golden": [(CASE, "kGoldenKeys")], "fail": [("harness/cases/expectations.cc", "kEntryKeys")],
    "skip": [("harness/cases/expectations.cc", "kEntryKeys")],
    "model.normal": [(MODEL, "kNormalKeys")], "model.light": [(MODEL, "kLightKeys")],
    "model.ambient": [(MODEL, "kAmbientKeys")], "model.diffuse": [(MODEL, "kDiffuseKeys")],
    "model.specular": [(MODEL, "kSpecularKeys")],
    "model.attenuation": [(MODEL, "kAttenuationKeys")], "model.cone": [(MODEL, "kConeKeys")],
    "model.fog": [(MODEL, "kFogKeys")],
}
FREE_TABLES = ("uniforms", "attributes", "reference", "corrections", "points", "formulas",
               "visibility", "names", "images")
TOML_HEADER = re.compile(r"^\s*\[\[?\s*([\w.]+)\s*\]\]?\s*(?:#.*)?$")
TOML_KEY = re.compile(r'^\s*("[^"]*"|[\w-]+(?:\.[\w-]+)*)\s*=')
# In prose: `[table] key` or `key = value` (a key, not a comparison such as `a == b`).
SPAN_TABLE_KEY = re.compile(r"^\[([\w.]+)\] ([a-z_]+)$")

FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
HEADING = re.compile(r"^ {0,3}(#{1,6})[ \t]+(.*?)(?:[ \t]+#+)?[ \t]*$")
EXPLICIT_ANCHOR = re.compile(r"<a\s[^>]*?\b(?:id|name)\s*=\s*[\"']?([^\"'\s>]+)", re.I)
# [text](target) or ![alt](target "title"); the text may hold one level of brackets.
LINK = re.compile(r"!?\[((?:[^\[\]]|\[[^\[\]]*\])*)\]\(\s*<?([^)\s>]*)>?(?:\s+\"[^\"]*\")?\s*\)")
CODE_SPAN = re.compile(r"(`+)(?!`)(.+?)(?<!`)\1(?!`)", re.S)
MD_NAME = re.compile(r"(?<![\w/.:-])((?:[\w.-]+/)*[\w.-]+\.md)(#[\w-]+)?(?![\w/-])")
FLAG = re.compile(r"^(--?[A-Za-z][\w-]*)(?:=.*)?$")
# A path component standing for any name: NAME.toml, ID, DIR, a one-letter x.frag.
PLACEHOLDER = re.compile(r"^(?:[A-Z][A-Z0-9_]*|[a-z])$")
# Files the docs name that are deliberately not in the repository, each with why.
ABSENT_BY_DESIGN = {
    "cases/expectations.toml": "a case folder's known failures and skips; none is committed",
}


def blank(text):
    """text with every character but newlines made a space, so offsets and lines stay."""
    return re.sub(r"[^\n]", " ", text)


def github_slug(heading):
    """The id GitHub gives a heading: its text as rendered, lowercased, punctuation but '-' and
    '_' removed, each space a '-'."""
    text = re.sub(r"!?\[((?:[^\[\]]|\[[^\[\]]*\])*)\]\([^)]*\)", r"\1", heading)  # links: text
    text = re.sub(r"<[^>]+>", "", text)  # HTML tags
    text = re.sub(r"`+", "", text)  # code spans keep their text
    text = text.replace("*", "")
    text = re.sub(r"(?<![\w])_+|_+(?![\w])", "", text)  # _emphasis_, not snake_case
    text = text.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


class Doc:
    """A Markdown file as prose (fenced blocks blanked, lines kept) and code lines (fenced, or
    indented 4 spaces after a blank line)."""

    def __init__(self, root, path):
        self.path = path  # relative to root, '/' separated
        with open(os.path.join(root, path), encoding="utf-8") as f:
            self.text = f.read()
        self.lines = self.text.split("\n")
        self.code = {}  # line number -> the line, for each line of code
        prose = []
        fence = None
        for number, line in enumerate(self.lines, 1):
            match = FENCE.match(line)
            if fence is None and match:
                fence = match.group(1)
                prose.append("")
            elif fence is not None:
                if match and match.group(1)[0] == fence[0] and len(match.group(1)) >= len(fence) \
                        and not line.strip()[len(match.group(1)):].strip():
                    fence = None
                else:
                    self.code[number] = line
                prose.append("")
            else:
                prose.append(line)
        self.prose = "\n".join(prose)
        # Indented code (4 spaces after a blank line): its commands are read as a fenced block's.
        after_blank = False
        for number, line in enumerate(prose, 1):
            indented = line.startswith("    ") and line.strip()
            if indented and (after_blank or number - 1 in self.code):
                self.code[number] = line
            after_blank = not line.strip()
        # Prose without its code spans: where links and prose file names are looked for.
        self.prose_no_spans = CODE_SPAN.sub(lambda m: blank(m.group(0)), self.prose)

    def line_of(self, offset):
        return self.prose.count("\n", 0, offset) + 1

    def spans(self):
        """(line, text) of each inline code span of the prose, its line breaks made spaces."""
        for match in CODE_SPAN.finditer(self.prose):
            if "\n\n" in match.group(0):
                continue
            yield self.line_of(match.start()), match.group(2).replace("\n", " ").strip()

    def anchors(self):
        slugs = set()
        seen = Counter()
        for number, line in enumerate(self.prose.split("\n"), 1):
            match = HEADING.match(line)
            if match:
                slug = github_slug(match.group(2))
                slugs.add(slug if seen[slug] == 0 else "%s-%d" % (slug, seen[slug]))
                seen[slug] += 1
        slugs.update(EXPLICIT_ANCHOR.findall(self.text))
        return slugs


class Help:
    """The flags `BINARY --help` and `BINARY SUB --help` list, read once each."""

    def __init__(self, binary):
        self.binary = binary
        self.cache = {}
        self.top = self.flags(None)
        self.subcommands = self.cache[None][1]

    def flags(self, sub):
        if sub not in self.cache:
            command = [self.binary] + ([sub] if sub else []) + ["--help"]
            out = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 universal_newlines=True, check=False).stdout
            flags, subs, section = set(), [], None
            for line in out.split("\n"):
                if re.match(r"^\S.*:$", line):
                    section = line[:-1].strip().lower()
                    continue
                match = re.match(r"^  (-\S+)", line)
                if match and section == "options":
                    for name in match.group(1).split(","):
                        flags.add(re.sub(r"\{.*", "", name))  # --no-x{false}
                match = re.match(r"^  ([a-z][\w-]*)\s", line)
                if match and section == "subcommands":
                    subs.append(match.group(1))
            if not flags:
                print("error: '%s' printed no options" % " ".join(command), file=sys.stderr)
                sys.exit(2)
            self.cache[sub] = (flags, subs)
        return self.cache[sub][0]


def cxx_string_list(source, name):
    """The strings of the C++ array `name` in `source`: its string literals, and each constant
    it lists, read from `constexpr std::string_view CONSTANT = "..."` in the same file."""
    with open(source, encoding="utf-8") as f:
        text = f.read()
    found = re.search(r"\b%s(?:\[\])?\s*=\s*\{(.*?)\};" % re.escape(name), text, re.S)
    if not found:
        sys.exit("check_docs.py: %s has no key list %s (KEY_LISTS names it)" % (source, name))
    strings = set(re.findall(r'"([^"]*)"', found.group(1)))
    for constant in re.findall(r"\b(k[A-Z]\w*)\b", re.sub(r'"[^"]*"', "", found.group(1))):
        value = re.search(r"\b%s\s*=\s*\"([^\"]*)\"" % constant, text)
        if not value:
            sys.exit("check_docs.py: %s: %s lists %s, not a string constant there"
                     % (source, name, constant))
        strings.add(value.group(1))
    return strings


def command_tokens(rest):
    """The words of a command line after its program, up to its end (an operator, a comment,
    an unmatched quote); a quoted word and a <placeholder> are one non-flag word."""
    rest = re.sub(r"<[^<>]*>", "X", rest)
    words, i = [], 0
    while i < len(rest):
        c = rest[i]
        if c.isspace():
            i += 1
            continue
        if c in "'\"":
            end = rest.find(c, i + 1)
            if end < 0:
                break  # the quote the command sits in closes here ('... --wrap 'shadecheck ...')
            words.append("Q")
            i = end + 1
            continue
        j = i
        while j < len(rest) and not rest[j].isspace() and rest[j] not in "'\"":
            j += 1
        word = rest[i:j]
        i = j
        if word.startswith(COMMAND_ENDS) or word in ("`", ")"):
            break
        words.append(word)
        if word.endswith(";"):
            break
    return words


SHADECHECK = re.compile(r"(?:^|(?<=[\s'\"(=`]))(?:[\w.~+-]*/)*shadecheck(?=\s)\s+(\S+)")


class Checker:
    """Collects the problems of the docs it is given, as (path, line, message)."""

    def __init__(self, root, help_):
        self.root = root
        self.help = help_
        self.problems = []
        self.anchor_cache = {}
        self.key_cache = {}
        self.files_by_name = {}  # a file's name -> its paths, sorted
        for folder, dirs, files in os.walk(root):
            dirs[:] = sorted(d for d in dirs if not d.startswith(".") and
                             not (folder == root and d.startswith("build")))
            for name in files:
                path = os.path.relpath(os.path.join(folder, name), root).replace(os.sep, "/")
                self.files_by_name.setdefault(name, []).append(path)

    def report(self, doc, line, message):
        self.problems.append((doc.path, line, message))

    # Links and anchors.

    def anchors_of(self, path):
        if path not in self.anchor_cache:
            self.anchor_cache[path] = Doc(self.root, path).anchors()
        return self.anchor_cache[path]

    def resolve(self, doc, target):
        """The repository path a relative target names from doc, or None if it leaves it."""
        base = os.path.dirname(doc.path)
        path = os.path.normpath(os.path.join(base, target)) if target else doc.path
        return None if path.startswith("..") else path.replace(os.sep, "/")

    def check_target(self, doc, line, target, what):
        file_part, _, anchor = target.partition("#")
        path = self.resolve(doc, file_part)
        if path is None or not os.path.exists(os.path.join(self.root, path)):
            self.report(doc, line, "%s '%s': no such file in the project" % (what, target))
            return
        if anchor and path.endswith(".md") and os.path.isfile(os.path.join(self.root, path)):
            if anchor not in self.anchors_of(path):
                self.report(doc, line, "%s '%s': no heading or <a id> '%s' in %s"
                            % (what, target, anchor, path))

    def check_links(self, doc):
        for match in LINK.finditer(doc.prose_no_spans):
            target = match.group(2)
            if not target or re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) \
                    or target.startswith("/"):
                continue  # a URL, mailto: or an absolute path: not the repository's
            self.check_target(doc, doc.line_of(match.start()), target, "link")

    # Files named in the text.

    def find(self, doc, name):
        """The repository path of a file the docs name, or None. A path with a folder is read from
        the top or beside doc; a bare NAME.md is any file of that name (a doc, or one a command
        writes, as docs/tradeoff/index.md)."""
        if "/" in name.rstrip("/"):
            for base in ("", os.path.dirname(doc.path)):
                path = os.path.normpath(os.path.join(base, name)).replace(os.sep, "/")
                if os.path.exists(os.path.join(self.root, path)):
                    return path
            return None
        if name in self.files_by_name:
            beside = os.path.normpath(os.path.join(os.path.dirname(doc.path), name))
            return beside if beside in self.files_by_name[name] else self.files_by_name[name][0]
        return None

    def check_named(self, doc, line, name, anchor=""):
        """name: a path as the docs write it, with no placeholder; anchor: '' or '#id'."""
        if name.rstrip("/") in ABSENT_BY_DESIGN:
            return
        path = self.find(doc, name)
        if path is None:
            self.report(doc, line, "'%s': no such file in the project" % name)
        elif anchor:
            self.check_target(doc, line, os.path.relpath(path, os.path.dirname(doc.path) or ".")
                              + anchor, "reference")

    @staticmethod
    def project_path(word):
        """(path, anchor) if word names a file of the repository, else None."""
        word = word.strip("'\"(),;:.[]")
        word = word.split("=", 1)[-1]
        word = re.sub(r":(\d|[A-Z]).*$", "", word)  # file:LINE:COL, file:12
        if not word or any(c in word for c in "*?<>{}$~\\…|") or "..." in word:
            return None
        path, _, anchor = word.partition("#")
        parts = path.rstrip("/").split("/")
        if any(PLACEHOLDER.match(os.path.splitext(p)[0]) for p in parts if not p.endswith(".md")):
            return None  # NAME.toml, ID, DIR
        if len(parts) > 1 and parts[0] in TOP_FOLDERS:
            return path, "#" + anchor if anchor else ""
        if len(parts) == 1 and (path in TOP_FILES or path.endswith(".md")):
            return path, "#" + anchor if anchor else ""
        if len(parts) > 1 and path.endswith(".md") and not parts[0].startswith("."):
            return path, "#" + anchor if anchor else ""
        return None

    def check_files(self, doc):
        for line, span in doc.spans():
            for word in span.split():
                found = self.project_path(word)
                if found:
                    self.check_named(doc, line, *found)
        # NAME.md in prose, out of links' targets and code: a doc the reader is sent to.
        prose = LINK.sub(lambda m: blank(m.group(0)), doc.prose_no_spans)  # links are checked
        prose = re.sub(r"\b[a-z][a-z0-9+.-]*://\S+", lambda m: blank(m.group(0)), prose)
        for match in MD_NAME.finditer(prose):
            found = self.project_path(match.group(0))
            if found:
                self.check_named(doc, doc.line_of(match.start()), *found)
        # In code blocks only references to docs (a comment's docs/x.md#y); other paths there
        # may be ones the commands create.
        for number, text in doc.code.items():
            for match in MD_NAME.finditer(text):
                found = self.project_path(match.group(0))
                if found:
                    self.check_named(doc, number, *found)

    # Flags.

    def check_command(self, doc, line, sub, words, where):
        if sub is None:
            known, name = self.help.top, "shadecheck"
        else:
            known, name = self.help.flags(sub), "shadecheck " + sub
        for word in words:
            match = FLAG.match(word.strip("[](),").rstrip("."))
            if match and match.group(1) not in known:
                self.report(doc, line, "%s: '%s %s' is not an option of '%s --help'"
                            % (where, name, match.group(1), name))

    def commands_in(self, text):
        """(subcommand or None, words) of each `shadecheck ...` in text."""
        for match in SHADECHECK.finditer(text):
            first, rest = match.group(1), text[match.end():]
            if first in self.help.subcommands:
                yield first, command_tokens(rest)
            elif first.startswith("-"):
                yield None, command_tokens(first + rest)

    def check_flags(self, doc):
        events = []  # (line, kind, payload), in order, so an option table sees the last command
        for line, span in doc.spans():
            events.append((line, "span", span))
        previous = None  # (subcommand, continues) of the last code line
        for number in sorted(doc.code):
            text = doc.code[number]
            found = list(self.commands_in(text))
            if found:
                for sub, words in found:
                    events.append((number, "code", (sub, words)))
                previous = (found[-1][0], text.rstrip().endswith("\\"))
            elif previous and number - 1 in doc.code and \
                    (previous[1] or re.match(r"^\s+\[?-", text)):
                # A continued line (after '\', or indented and starting with a flag).
                events.append((number, "code", (previous[0], command_tokens(text))))
                previous = (previous[0], text.rstrip().endswith("\\"))
            else:
                previous = None
        header, rows = None, None  # the table being read: its first header cell, its row count
        for number, line in enumerate(doc.prose.split("\n"), 1):
            if not line.lstrip().startswith("|"):
                header, rows = None, None
                continue
            cells = [c.strip() for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]] or [""]
            if header is None:
                header, rows, start = cells[0].strip("*").lower(), 0, number
                continue
            rows += 1  # the first row is the delimiter row
            match = re.match(r"^`(-[^`\s]*)", cells[0])
            if rows > 1 and header in OPTION_HEADERS and match:
                events.append((number, "table", (start, match.group(1))))
        events.sort(key=lambda e: (e[0], e[1] != "code"))
        seen = []  # (line, subcommand) of each command checked so far
        for line, kind, payload in events:
            if kind == "code":
                sub, words = payload
                self.check_command(doc, line, sub, words, "shell block")
                seen.append((line, sub))
            elif kind == "span":
                found = list(self.commands_in(payload))
                first = payload.split(" ", 1)
                if not found and first[0] in self.help.subcommands:  # `run --strict`
                    found = [(first[0], command_tokens(first[1] if len(first) > 1 else ""))]
                for sub, words in found:
                    self.check_command(doc, line, sub, words, "code span")
                    seen.append((line, sub))
            else:  # an option table's flag is the last command's before the table
                start, flag = payload
                before = [sub for at, sub in seen if at < start and sub]
                if not before:
                    self.report(doc, line, "option table: no shadecheck command before it to"
                                           " say whose option '%s' is" % flag)
                else:
                    self.check_command(doc, line, before[-1], [flag], "option table")

    def check(self, doc):
        self.check_links(doc)
        self.check_files(doc)
        self.check_flags(doc)
        self.check_keys(doc)

    # TOML keys.

    def keys_of(self, table):
        """The keys the parsers take in `table`, or None for a table of names of one's own."""
        table = re.sub(r"^object\.(model|quad)$", r"object.\1", table)
        if table.split(".")[0] in FREE_TABLES:
            return None
        if table not in self.key_cache:
            keys = set()
            for source, name in KEY_LISTS.get(table, []):
                keys |= cxx_string_list(os.path.join(ROOT, source), name)
            self.key_cache[table] = keys
        return self.key_cache[table]

    def check_key(self, doc, line, table, key):
        key = key.strip('"')
        if table == "sweep":  # a dotted path: TABLE.KEY, or a top-level key
            table, _, key = key.rpartition(".")
            table = re.sub(r"\[\d+\]", "", table)
        keys = self.keys_of(table)
        if keys is not None and key not in keys:
            where = "[%s]" % table if table else "the top level"
            self.report(doc, line, "TOML key '%s' of %s: no parser of it takes that key (%s)"
                        % (key, where, ", ".join(sorted(keys)) or "no keys"))

    def check_keys(self, doc):
        table, fence = None, None
        for number, line in enumerate(doc.lines, 1):
            match = FENCE.match(line)
            if match and fence is None:
                fence = match.group(1)
                table = "" if line.strip()[len(fence):].strip() == "toml" else None
                continue
            if match and fence is not None and match.group(1)[0] == fence[0]:
                fence, table = None, None
                continue
            if fence is None or table is None:
                continue
            header = TOML_HEADER.match(line)
            if header:
                table = header.group(1)
                head, _, last = table.rpartition(".")  # [model.light]: the key light of [model]
                self.check_key(doc, number, head, last)
                continue
            key = TOML_KEY.match(line)
            if key:
                self.check_key(doc, number, table, key.group(1))
        for number, span in doc.spans():
            match = SPAN_TABLE_KEY.match(span)
            if match:
                self.check_key(doc, number, match.group(1), match.group(2))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("binary", help="the shadecheck binary whose --help lists the flags")
    parser.add_argument("--root", default=ROOT, help="the repository (default: this file's)")
    args = parser.parse_args(argv)
    if not os.access(args.binary, os.X_OK):
        print("error: %s is not an executable" % args.binary, file=sys.stderr)
        return 2
    checker = Checker(os.path.abspath(args.root), Help(args.binary))
    for name in docs_of(checker.root):
        checker.check(Doc(checker.root, name))
    order = {name: i for i, name in enumerate(docs_of(checker.root))}
    problems = sorted(set(checker.problems), key=lambda p: (order[p[0]], p[1], p[2]))
    for path, line, message in problems:
        print("%s:%d: %s" % (path, line, message))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
