#!/usr/bin/env bash
# The ready set-ups of platforms/ end to end, without the platforms: each entry script runs under a
# temporary root laid out as its platform lays it out, under that platform's limits where a
# process can have them, on four submissions (the lecture's shaders, one wrong shader, nothing that
# compiles, an empty folder); each results file must pass check_results.py and the scores must
# order as correct > wrong >= non-compiling = empty = 0. Then the scripts' fallbacks: a missing
# binary, and fake binaries that crash, hang, write half a file or too large a one, must each
# still leave a valid file with score 0 (or PrairieLearn's gradable false).
#
# Usage: platform_setups_test.sh SHADECHECK_BINARY
# Needs python3 with jsonschema (check_results.py), prlimit and timeout (util-linux, coreutils);
# jq makes the PrairieLearn and Classroom scripts' trimming run as on their images.
#
# Assumes of `shadecheck grade` (issue 31's contract): `--platform gradescope|prairielearn|classroom
# --platform-file PATH` writes PATH, whole, when the run ends with exit 0 or 1 (an ungradable
# submission included); the lecture's own shaders earn full points; a Classroom Markdown summary,
# if shadecheck writes one, is PATH with .md for .json (grade.sh builds one with jq otherwise).
set -u

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
[ $# -eq 1 ] && [ -x "$1" ] || { echo "usage: $0 SHADECHECK_BINARY" >&2; exit 2; }
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok: $*"; }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

# The four submissions.
subs=$work/submissions
mkdir -p "$subs/correct" "$subs/wrong" "$subs/broken" "$subs/empty"
cp "$repo"/shaders/*.vert "$repo"/shaders/*.frag "$subs/correct/"
cp "$subs"/correct/* "$subs/wrong/"
cp "$repo"/tests/submissions/specular_zeroed/*.frag "$subs/wrong/"  # phong's highlight wrong
cp "$subs"/correct/* "$subs/broken/"
for file in "$subs"/broken/*; do printf '\nthis is not GLSL\n' >> "$file"; done  # every stage fails

# score PLATFORM FILE: the submission's score as a fraction of the maximum (PrairieLearn's
# gradable false counts 0: nothing was awarded).
score() {
  python3 - "$1" "$2" <<'EOF'
import base64, json, sys
platform, path = sys.argv[1], sys.argv[2]
text = open(path, encoding="utf-8").read().strip()
if platform == "classroom":
    for line in text.splitlines():
        if line.startswith("result="):
            text = base64.b64decode(line[len("result="):]).decode()
doc = json.loads(text)
if platform == "gradescope":
    most = sum(t.get("max_score", 0) for t in doc.get("tests", []))
    print(doc["score"] / most if most else 0)
elif platform == "prairielearn":
    print(doc["score"] if doc.get("gradable", True) else 0)
else:
    print(sum(t["score"] for t in doc["tests"]) / doc["max_score"] if doc["max_score"] else 0)
EOF
}

# run PLATFORM SUBMISSION_DIR ROOT [ENV=VALUE...]: lays out ROOT as the platform does, runs its
# entry script there under its limits, and prints the file to check.
run() {
  local platform=$1 submission=$2 root=$3
  shift 3
  mkdir -p "$root"
  case $platform in
    gradescope)
      mkdir -p "$root/submission" "$root/results"
      cp -R "$submission"/. "$root/submission/"
      # Gradescope's 768 MB, as an address-space limit (stricter: it counts mappings, not pages).
      env AUTOGRADER_ROOT="$root" SHADECHECK="$bin" "$@" timeout 700 \
        prlimit --as=805306368 "$repo/platforms/gradescope/run_autograder" > "$root/log" 2>&1
      echo "$root/results/results.json" ;;
    prairielearn)
      mkdir -p "$root/student" "$root/data"
      cp -R "$submission"/. "$root/student/"  # /grade/results is left for the script to make
      env GRADE_ROOT="$root" SHADECHECK="$bin" "$@" timeout 600 \
        "$repo/platforms/prairielearn/grade.sh" > "$root/log" 2>&1
      echo "$root/results/results.json" ;;
    classroom)
      mkdir -p "$root/workspace" "$root/runner_temp"
      cp -R "$submission"/. "$root/workspace/"
      : > "$root/github_output"
      : > "$root/step_summary"
      env GITHUB_WORKSPACE="$root/workspace" RUNNER_TEMP="$root/runner_temp" \
        GITHUB_OUTPUT="$root/github_output" GITHUB_STEP_SUMMARY="$root/step_summary" \
        SHADECHECK="$bin" "$@" timeout 700 \
        bash "$repo/platforms/classroom/.github/shadecheck/grade.sh" > "$root/log" 2>&1
      echo "$root/github_output" ;;
  esac
}

# check PLATFORM FILE WHAT: the file passes check_results.py.
check() {
  local problems
  if problems=$(python3 "$here/check_results.py" "$1" "$2" 2>&1); then
    ok "$1 $3: valid"
    return 0
  fi
  bad "$1 $3: $(head -n 5 <<< "$problems")"
  return 1
}

for platform in gradescope prairielearn classroom; do
  declare -A got=()
  for name in correct wrong broken empty; do
    file=$(run "$platform" "$subs/$name" "$work/$platform/$name")
    if check "$platform" "$file" "$name"; then
      got[$name]=$(score "$platform" "$file")
    else
      got[$name]=invalid
      tail -n 5 "$work/$platform/$name/log" | sed 's/^/    /'
    fi
  done
  if [ "$platform" = classroom ]; then
    [ -s "$work/$platform/correct/step_summary" ] && ok "classroom: a step summary" ||
      bad "classroom: no Markdown in \$GITHUB_STEP_SUMMARY"
  fi
  echo "$platform scores: correct ${got[correct]}, wrong ${got[wrong]}, broken ${got[broken]}, empty ${got[empty]}"
  if python3 -c 'import sys
c, w, b, e = map(float, sys.argv[1:])
sys.exit(not (c > w >= b and b == e == 0 and abs(c - 1) < 1e-6))' \
    "${got[correct]}" "${got[wrong]}" "${got[broken]}" "${got[empty]}" 2> /dev/null; then
    ok "$platform: correct (full points) > wrong >= non-compiling = empty = 0"
  else
    bad "$platform: the scores do not order as correct (1) > wrong >= non-compiling = empty = 0"
  fi
  unset got
done

# The fallbacks. A fake shadecheck lists one case and then, by FAKE, crashes, hangs, writes half
# a file, or a file over PrairieLearn's 1 MB.
fake=$work/fake-shadecheck
cat > "$fake" <<'EOF'
#!/usr/bin/env bash
[ "$1" = list ] && { echo ambient/basic; exit 0; }
while [ $# -gt 0 ]; do [ "$1" = --platform-file ] && out=$2; shift; done
case $FAKE in
  crash) printf '{"score": 1' > "$out"; kill -SEGV $$ ;;
  hang) sleep 600 ;;
  half) printf '{"score": 1, "tests": [' > "$out"; exit 1 ;;
  huge) python3 -c 'import json, sys
png = "data:image/png;base64," + "A" * 1_500_000
json.dump({"gradable": True, "score": 0, "message": "m", "images": [{"label": "x", "url": png}],
           "tests": [{"name": "ambient/basic", "points": 0, "max_points": 1, "images": [{"url": png}]}]},
          open(sys.argv[1], "w"))' "$out"; exit 1 ;;
esac
EOF
chmod +x "$fake"
for platform in gradescope prairielearn classroom; do
  for mode in missing crash hang half huge; do
    [ "$mode" = huge ] && [ "$platform" != prairielearn ] && continue
    root=$work/fallback/$platform/$mode
    if [ "$mode" = missing ]; then
      file=$(run "$platform" "$subs/correct" "$root" SHADECHECK=/nonexistent/shadecheck)
    else
      # hang: a budget of 12 s, 10 of them reserve, so the script stops the fake after 7 s.
      file=$(run "$platform" "$subs/correct" "$root" SHADECHECK="$fake" FAKE="$mode" \
        SHADECHECK_BUDGET=12 SHADECHECK_RESERVE=10)
    fi
    check "$platform" "$file" "fallback ($mode)" || { tail -n 5 "$root/log" | sed 's/^/    /'; continue; }
    value=$(score "$platform" "$file")
    if [ "$mode" = huge ]; then
      # Trimmed to fit (images dropped) if jq is there, else refused as too large: either is valid.
      ok "prairielearn fallback (huge): $(wc -c < "$file") bytes"
    elif python3 -c 'import sys; sys.exit(float(sys.argv[1]) != 0)' "$value"; then
      ok "$platform fallback ($mode): score 0"
    else
      bad "$platform fallback ($mode): score $value, not 0"
    fi
  done
done

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
