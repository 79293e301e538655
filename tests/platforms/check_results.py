#!/usr/bin/env python3
"""Checks a results file that `shadecheck grade --platform P --platform-file F` (or an entry
script's fallback) wrote, against the platform's published rules and shadecheck's contract.

Usage: check_results.py gradescope|prairielearn|classroom FILE...

Prints `FILE: what is wrong` for each problem and exits 1 if there was any, 0 if none.
The schemas beside this file hold the rules a JSON Schema can state; this file adds the rest
(README.md beside it lists every rule and where it comes from). Works with python3-jsonschema
4.10 (Debian 12) and later.
"""
import base64
import binascii
import json
import math
import os
import re
import sys

import jsonschema

HERE = os.path.dirname(os.path.abspath(__file__))
SCHEMAS = {
    "gradescope": "gradescope_results.schema.json",
    "prairielearn": "prairielearn_results.schema.json",
    "classroom": "classroom_result.schema.json",
}
# PrairieLearn: "this file should be limited to 1 MB". Taken as 10^6 bytes, the stricter reading.
PRAIRIELEARN_MAX_BYTES = 1_000_000
# The reporter reads the result from an environment variable (NAME_RESULTS=base64); Linux refuses
# an execve whose single "NAME=value" string, with its NUL, exceeds MAX_ARG_STRLEN (32 pages).
ENV_STRING_MAX = 131072
TOLERANCE = 1e-6
# What shadecheck calls a test students may not see yet, on the platforms that show every test at
# once (PrairieLearn, Classroom): such a test gives away nothing but its points.
HIDDEN_NAME = "hidden case"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
DATA_URL = re.compile(r"data:[\w.+-]+/[\w.+-]+;base64,")


class Bad(Exception):
    """A problem that stops the checks of one file."""


def _no_constants(name):
    raise Bad(f"not valid JSON: {name} (JSON has no NaN or Infinity)")


def _no_duplicates(pairs):
    seen = {}
    for key, value in pairs:
        if key in seen:
            raise Bad(f"not valid JSON for the platform: key {key!r} given twice in one object")
        seen[key] = value
    return seen


def parse_json(data):
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise Bad(f"not UTF-8: {error}")
    try:
        return json.loads(text, parse_constant=_no_constants, object_pairs_hook=_no_duplicates)
    except json.JSONDecodeError as error:
        raise Bad(f"not valid JSON: {error}")


def classroom_payload(data):
    """The reporter's input is base64 of the JSON. Accepts the JSON itself, its base64, or a
    $GITHUB_OUTPUT file with a `result=BASE64` line. Returns (JSON bytes, base64 length or None)."""
    text = data.decode("utf-8", "replace").strip()
    if text.startswith("{"):
        return data, None
    encoded = text
    for line in text.splitlines():
        if line.startswith("result="):
            encoded = line[len("result="):].strip()
    try:
        return base64.b64decode(encoded, validate=True), len(encoded)
    except (binascii.Error, ValueError) as error:
        raise Bad(f"neither JSON nor base64 of it: {error}")


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def schema_problems(platform, doc):
    with open(os.path.join(HERE, SCHEMAS[platform]), encoding="utf-8") as file:
        schema = json.load(file)
    validator = jsonschema.Draft202012Validator(schema)
    out = []
    for error in sorted(validator.iter_errors(doc), key=lambda e: list(map(str, e.absolute_path))):
        where = "/".join(str(part) for part in error.absolute_path) or "(top level)"
        out.append(f"{where}: {error.message}")
    return out


def gradescope_problems(doc):
    out = []
    tests = doc.get("tests") if isinstance(doc.get("tests"), list) else []
    total = 0.0
    for i, test in enumerate(tests):
        if not isinstance(test, dict):
            continue
        where = f"tests/{i} ({test.get('name', '?')})"
        for key in ("name", "score", "max_score", "status"):
            if key not in test:
                out.append(f"{where}: shadecheck's contract gives every test {key!r}")
        score, max_score = test.get("score"), test.get("max_score")
        if is_number(score):
            total += score
            if score < 0:
                out.append(f"{where}: score {score} is below 0")
        if is_number(score) and is_number(max_score):
            if score > max_score + TOLERANCE:
                out.append(f"{where}: score {score} is above its max_score {max_score}")
            if test.get("status") == "failed" and score > TOLERANCE:
                out.append(f"{where}: status failed but score {score} (only a pass earns points)")
            if test.get("status") == "passed" and score < max_score - TOLERANCE:
                out.append(f"{where}: status passed but score {score} of {max_score}")
    outputs = [("output", doc.get("output"))] + [
        (f"tests/{i} ({t.get('name', '?')}): output", t.get("output"))
        for i, t in enumerate(tests) if isinstance(t, dict)]
    for where, output in outputs:
        if isinstance(output, str) and DATA_URL.search(output):
            out.append(f"{where} carries a data: URL: Gradescope's published formats (html is"
                       " sanitised, md is 'some basic Markdown') do not say one renders")
    score = doc.get("score")
    if is_number(score) and tests and abs(total - score) > TOLERANCE:
        out.append(f"score {score} is not the sum of the tests' scores {total:.6f}"
                   " (Gradescope shows the top-level score; the tests would say otherwise)")
    if is_number(score) and score < 0:
        out.append(f"score {score} is below 0")
    if not tests and not str(doc.get("output", "")).strip():
        out.append("no tests and no output: a submission that cannot be graded needs an output saying why")
    return out


def prairielearn_problems(doc, size):
    out = []
    if size > PRAIRIELEARN_MAX_BYTES:
        out.append(f"{size} bytes: more than the 1 MB ({PRAIRIELEARN_MAX_BYTES} bytes) PrairieLearn allows")
    tests = doc.get("tests") if isinstance(doc.get("tests"), list) else []
    points = max_points = 0.0
    for i, test in enumerate(tests):
        if not isinstance(test, dict):
            continue
        where = f"tests/{i} ({test.get('name', '?')})"
        p, m = test.get("points"), test.get("max_points")
        if is_number(p) and is_number(m):
            points += p
            max_points += m
            if p > m + TOLERANCE:
                out.append(f"{where}: points {p} are above its max_points {m}")
            if p < 0:
                out.append(f"{where}: points {p} are below 0")
        out += image_problems(test.get("images"), where)
        if test.get("name") == HIDDEN_NAME:
            told = [key for key in ("description", "message", "output") if test.get(key)]
            if test.get("images"):
                told.append("images")
            if told:
                out.append(f"{where}: a hidden test gives away its {', '.join(told)}")
    out += image_problems(doc.get("images"), "images")
    gradable = doc.get("gradable", True)
    score = doc.get("score")
    if gradable is False:
        if not doc.get("format_errors"):
            out.append("gradable false without format_errors saying why")
    elif is_number(score) and max_points > 0 and abs(score - points / max_points) > TOLERANCE:
        out.append(f"score {score} is not sum(points)/sum(max_points) = {points:g}/{max_points:g}"
                   f" = {points / max_points:.6f}")
    return out


def image_problems(images, where):
    out = []
    for i, image in enumerate(images if isinstance(images, list) else []):
        url = image.get("url") if isinstance(image, dict) else image
        if not isinstance(url, str):
            continue
        head, _, payload = url.partition(",")
        if not (head.startswith("data:image/") and head.endswith(";base64")):
            out.append(f"{where}/images/{i}: url is not a data:image/...;base64, URL")
            continue
        try:
            data = base64.b64decode(payload, validate=True)
        except (binascii.Error, ValueError):
            out.append(f"{where}/images/{i}: the data URL's base64 does not decode")
            continue
        if head == "data:image/png;base64" and not data.startswith(PNG_SIGNATURE):
            out.append(f"{where}/images/{i}: the data URL says image/png but holds no PNG")
    return out


def classroom_problems(doc, encoded_length, runner):
    out = []
    tests = doc.get("tests") if isinstance(doc.get("tests"), list) else []
    # notify-classroom.js: totalPoints += score for each test, left to right, in doubles (as here).
    total = 0.0
    for i, test in enumerate(tests):
        if not isinstance(test, dict):
            continue
        score = test.get("score")
        if is_number(score):
            total += score
        if test.get("name") == HIDDEN_NAME and test.get("message"):
            out.append(f"tests/{i}: a hidden test gives away its message")
        if "line_no" not in test:
            out.append(f"tests/{i} ({test.get('name', '?')}): no line_no: the reporter prints"
                       " 'name - line undefined' (give 0)")
    max_score = doc.get("max_score")
    if is_number(max_score) and total > max_score + TOLERANCE:
        out.append(f"the reporter's total {total!r} is above max_score {max_score}")
    if not math.isfinite(total):
        out.append("the reporter's total is not a finite number")
    shown = js_number(total)
    if "." in shown and len(shown.split(".")[1]) > 6:
        out.append(f"the reporter would print 'Points {shown}/{js_number(max_score)}': the tests'"
                   " scores do not add up exactly in floating point; round them so they do")
    statuses = [t.get("status") for t in tests if isinstance(t, dict)]
    if doc.get("status") == "pass" and any(s != "pass" for s in statuses):
        out.append("status pass, but not every test passed")
    if doc.get("status") != "pass" and statuses and all(s == "pass" for s in statuses):
        out.append(f"status {doc.get('status')!r}, but every test passed")
    if encoded_length is None:
        encoded_length = len(base64.b64encode(json.dumps(doc).encode("utf-8")))
    env_string = len(f"{runner.upper()}_RESULTS=") + encoded_length + 1
    if env_string > ENV_STRING_MAX:
        out.append(f"the base64 result is {encoded_length} bytes: as the reporter's environment variable"
                   f" {runner.upper()}_RESULTS it passes Linux's {ENV_STRING_MAX}-byte limit on one"
                   " variable, and the reporter step cannot start")
    return out


def js_number(value):
    """A number as JavaScript's String() prints it (the reporter's `${totalPoints}`), for the
    values scores take: the shortest round trip, without Python's '.0'."""
    if not is_number(value):
        return str(value)
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def problems(platform, path, runner="shadecheck"):
    """Every problem of one file, as strings without the file name."""
    try:
        with open(path, "rb") as file:
            data = file.read()
    except OSError as error:
        return [f"cannot read: {error.strerror}"]
    try:
        encoded_length = None
        if platform == "classroom":
            data, encoded_length = classroom_payload(data)
        doc = parse_json(data)
    except Bad as error:
        return [str(error)]
    if not isinstance(doc, dict):
        return ["the top level is not a JSON object"]
    out = schema_problems(platform, doc)
    if platform == "gradescope":
        out += gradescope_problems(doc)
    elif platform == "prairielearn":
        out += prairielearn_problems(doc, os.path.getsize(path))
    else:
        out += classroom_problems(doc, encoded_length, runner)
    return out


def main(argv):
    if len(argv) < 3 or argv[1] not in SCHEMAS:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    found = False
    for path in argv[2:]:
        for problem in problems(argv[1], path):
            print(f"{path}: {problem}")
            found = True
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
