#!/usr/bin/env python3
"""Self-test of check_results.py: a good file per platform must pass, and each bad one, breaking
one rule, must fail with a message naming that rule. Run: python3 check_results_selftest.py"""
import base64
import copy
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKER = os.path.join(HERE, "check_results.py")

PNG = base64.b64encode(b"\x89PNG\r\n\x1a\n" + b"\0" * 16).decode()

GRADESCOPE = {
    "score": 10.0, "execution_time": 12, "output": "**alice**: 10 of 20 points",
    "output_format": "md", "stdout_visibility": "hidden",
    "tests": [
        {"name": "directional/basic", "score": 10.0, "max_score": 10.0, "status": "passed",
         "output": "pass", "output_format": "md", "tags": ["directional"], "visibility": "visible"},
        {"name": "point/basic", "score": 0, "max_score": 10.0, "status": "failed",
         "output": "outside by 0.65 in r at (32, 5)", "output_format": "md", "tags": ["point"],
         "visibility": "after_due_date"},
    ],
}
PRAIRIELEARN = {
    "gradable": True, "score": 0.5, "message": "10 of 20 points", "output": "...",
    "tests": [
        {"name": "directional/basic", "description": "directional", "points": 10, "max_points": 10,
         "message": "pass", "output": ""},
        {"name": "point/basic", "description": "point", "points": 0, "max_points": 10,
         "message": "outside by 0.65", "output": "",
         "images": [{"label": "actual", "url": "data:image/png;base64," + PNG}]},
        {"name": "hidden case", "description": "", "points": 0, "max_points": 0, "message": ""},
    ],
}
CLASSROOM = {
    "version": 1, "status": "fail", "max_score": 20,
    "tests": [
        {"name": "directional/basic", "status": "pass", "score": 10, "message": "", "line_no": 0},
        {"name": "point/basic", "status": "fail", "score": 0, "message": "outside by 0.65", "line_no": 0},
    ],
}


def edit(doc, change):
    doc = copy.deepcopy(doc)
    change(doc)
    return doc


def text(doc):
    return json.dumps(doc)


# (name, file contents, a phrase the checker's message must contain)
BAD = {
    "gradescope": [
        ("nan score", text(GRADESCOPE).replace('"score": 10.0,', '"score": NaN,', 1), "NaN"),
        ("status passing", text(edit(GRADESCOPE, lambda d: d["tests"][0].update(status="pass"))), "'pass' is not one of"),
        ("visibility", text(edit(GRADESCOPE, lambda d: d["tests"][1].update(visibility="later"))), "'later' is not one of"),
        ("output_format", text(edit(GRADESCOPE, lambda d: d.update(output_format="markdown"))), "'markdown' is not one of"),
        ("score as string", text(edit(GRADESCOPE, lambda d: d["tests"][0].update(score="10"))), "is not of type 'number'"),
        ("score above max", text(edit(GRADESCOPE, lambda d: d["tests"][0].update(score=12.0))), "above its max_score"),
        ("sum differs", text(edit(GRADESCOPE, lambda d: d.update(score=15.0))), "not the sum of the tests"),
        ("no score anywhere", text(edit(GRADESCOPE, lambda d: (d.pop("score"), d["tests"][1].pop("score")))), "(top level)"),
        ("ungradable without why", text({"score": 0}), "needs an output saying why"),
        ("truncated", text(GRADESCOPE)[:-20], "not valid JSON"),
        ("duplicate key", '{"score": 0, "score": 1, "output": "x"}', "given twice"),
        ("image in output", text(edit(GRADESCOPE, lambda d: d["tests"][1].update(
            output='<img src="data:image/png;base64,' + PNG + '">', output_format="html"))), "carries a data: URL"),
    ],
    "prairielearn": [
        ("score above 1", text(edit(PRAIRIELEARN, lambda d: d.update(score=50))), "greater than the maximum of 1"),
        ("gradable without score", text(edit(PRAIRIELEARN, lambda d: d.pop("score"))), "'score' is a required property"),
        ("gradable as string", text(edit(PRAIRIELEARN, lambda d: d.update(gradable="false"))), "is not of type 'boolean'"),
        ("score not the ratio", text(edit(PRAIRIELEARN, lambda d: d.update(score=0.75))), "sum(points)/sum(max_points)"),
        ("points above max", text(edit(PRAIRIELEARN, lambda d: d["tests"][0].update(points=11))), "above its max_points"),
        ("image not data url", text(edit(PRAIRIELEARN, lambda d: d["tests"][1]["images"][0].update(url="actual.png"))), "not a data:image"),
        ("image without url", text(edit(PRAIRIELEARN, lambda d: d.update(images=[{"label": "x"}]))), "images/0"),
        ("over 1 MB", text(edit(PRAIRIELEARN, lambda d: d.update(output="x" * 1_000_001))), "more than the 1 MB"),
        ("format_errors number", text({"gradable": False, "format_errors": 3}), "format_errors"),
        ("ungradable without why", text({"gradable": False, "message": "no"}), "without format_errors"),
        ("infinity", text(PRAIRIELEARN).replace('"score": 0.5', '"score": Infinity'), "Infinity"),
        ("png that is none", text(edit(PRAIRIELEARN, lambda d: d["tests"][1]["images"][0].update(
            url="data:image/png;base64," + base64.b64encode(b"GIF89a").decode()))), "holds no PNG"),
        ("hidden with message", text(edit(PRAIRIELEARN, lambda d: d["tests"][2].update(message="phong/secret: fail"))),
         "hidden test gives away its message"),
        ("hidden with image", text(edit(PRAIRIELEARN, lambda d: d["tests"][2].update(
            images=[{"label": "actual", "url": "data:image/png;base64," + PNG}]))), "gives away its images"),
    ],
    "classroom": [
        ("status passed", text(edit(CLASSROOM, lambda d: d["tests"][0].update(status="passed"))), "'passed' is not one of"),
        ("no tests", text(edit(CLASSROOM, lambda d: d.update(tests=[]))), "tests: []"),
        ("no max_score", text(edit(CLASSROOM, lambda d: d.pop("max_score"))), "'max_score' is a required property"),
        ("test without score", text(edit(CLASSROOM, lambda d: d["tests"][1].pop("score"))), "'score' is a required property"),
        ("total above max", text(edit(CLASSROOM, lambda d: d.update(max_score=5))), "above max_score"),
        ("float noise", text(edit(CLASSROOM, lambda d: d.update(tests=[
            {"name": f"c{i}", "status": "pass", "score": 0.1, "line_no": 0} for i in range(10)], status="pass", max_score=1))),
         "would print 'Points 0.9999999999999999/1'"),
        ("status pass with a failure", text(edit(CLASSROOM, lambda d: d.update(status="pass"))), "not every test passed"),
        ("no line_no", text(edit(CLASSROOM, lambda d: d["tests"][0].pop("line_no"))), "line undefined"),
        ("too big for env", text(edit(CLASSROOM, lambda d: d["tests"][1].update(message="x" * 100_000))), "limit on one variable"),
        ("bad base64", "result=@@not-base64@@", "neither JSON nor base64"),
        ("hidden with message", text(edit(CLASSROOM, lambda d: d["tests"][1].update(name="hidden case"))),
         "hidden test gives away its message"),
    ],
}
GOOD = {
    "gradescope": [text(GRADESCOPE), text({"score": 0, "output": "cannot grade: shadecheck crashed"})],
    "prairielearn": [text(PRAIRIELEARN), text({"gradable": False, "format_errors": ["no shader files"], "message": "x"})],
    "classroom": [text(CLASSROOM), base64.b64encode(text(CLASSROOM).encode()).decode(),
                  "result=" + base64.b64encode(text(CLASSROOM).encode()).decode() + "\n"],
}


def run(platform, contents, folder, name):
    path = os.path.join(folder, f"{platform}-{name.replace(' ', '_')}.json")
    with open(path, "w", encoding="utf-8") as file:
        file.write(contents)
    result = subprocess.run([sys.executable, CHECKER, platform, path], capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def main():
    failures = passed = 0
    with tempfile.TemporaryDirectory() as folder:
        for platform, goods in GOOD.items():
            for i, contents in enumerate(goods):
                code, output = run(platform, contents, folder, f"good{i}")
                if code != 0 or output:
                    print(f"FAIL {platform} good file {i} refused (exit {code}):\n{output[:600]}")
                    failures += 1
                else:
                    passed += 1
        for platform, bads in BAD.items():
            for name, contents, phrase in bads:
                code, output = run(platform, contents, folder, name)
                if code != 1 or phrase not in output:
                    print(f"FAIL {platform} bad file '{name}': exit {code}, wanted a message with"
                          f" {phrase!r}, got:\n{output[:600]}")
                    failures += 1
                else:
                    passed += 1
    print(f"{passed} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
