#!/usr/bin/env bash
# PrairieLearn's entrypoint for a shadecheck question (docs: "External Grading"): the student's
# files are in /grade/student, the results go to /grade/results/results.json, which PrairieLearn
# does not create, at most 1 MB. Whatever happens it leaves a valid file: shadecheck writes it, and
# when shadecheck does not (not installed, crashed, killed, out of time, too large) this script
# writes one with gradable false, so the student loses no attempt to a fault of the grader.
#
# Every path is an environment variable with PrairieLearn's default, so a test can run it under a
# temporary root (tests/platforms/platform_setups_test.sh).
set -u
GRADE_ROOT=${GRADE_ROOT:-/grade}
SUBMISSION=${SUBMISSION:-$GRADE_ROOT/student}
RESULTS=${RESULTS:-$GRADE_ROOT/results/results.json}
SHADECHECK=${SHADECHECK:-shadecheck}
BUDGET=${SHADECHECK_BUDGET:-300}       # info.json's "timeout" (at most 600): keep the two equal
RESERVE=${SHADECHECK_RESERVE:-30}      # kept back for start-up and this script
JOBS=${SHADECHECK_JOBS:-$(nproc 2> /dev/null || echo 1)}
MAX_BYTES=1000000                      # "this file should be limited to 1 MB"
read -r -a EXTRA <<< "${SHADECHECK_ARGS:-}"

start=$(date +%s)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$(dirname "$RESULTS")"

json_string() {  # printable ASCII only (stderr may hold any bytes), escaped
  local s
  s=$(printf '%s' "$1" | LC_ALL=C tr -cd '\11\12\40-\176')
  s=${s//\\/\\\\}; s=${s//\"/\\\"}; s=${s//$'\t'/\\t}; s=${s//$'\n'/\\n}
  printf '"%s"' "$s"
}

whole_json() {  # jq is in the image (Dockerfile); python3 or the outer braces where it is not
  [ -s "$1" ] || return 1
  if command -v jq > /dev/null; then
    jq -e 'type == "object"' "$1" > /dev/null 2>&1
  elif command -v python3 > /dev/null; then
    python3 -c 'import json, sys
def no(name): raise ValueError(name)
json.load(open(sys.argv[1], encoding="utf-8"), parse_constant=no)' "$1" 2> /dev/null
  else
    [ "$(tr -d ' \n\r\t' < "$1" | head -c 1)" = "{" ] && [ "$(tr -d ' \n\r\t' < "$1" | tail -c 1)" = "}" ]
  fi
}

fail() {  # gradable false: no points awarded or lost, no attempt used
  local why=$1 detail=${2:-}
  printf '{"gradable": false, "format_errors": [%s], "message": %s, "output": %s}\n' \
    "$(json_string "shadecheck could not grade this submission: $why")" \
    "$(json_string "shadecheck could not grade this submission: $why This is not a verdict on your shaders.")" \
    "$(json_string "$detail")" > "$RESULTS.tmp" && mv -f "$RESULTS.tmp" "$RESULTS"
  echo "grade.sh: $why" >&2
  exit 0
}

size() { wc -c < "$1"; }

bin=$(command -v "$SHADECHECK") || fail "the shadecheck program is not installed in the grading image ('$SHADECHECK' is not on PATH)."
[ -d "$SUBMISSION" ] || mkdir -p "$SUBMISSION"
cd "$work" || fail "cannot enter a temporary folder."

# grade fits the cases into what is left of the budget (--time-budget: each case's timeout
# is its share), so even a shader that loops on every case ends before the platform's limit.
left=$((BUDGET - RESERVE - ($(date +%s) - start)))
((left > 0)) || fail "no time left to grade within the $BUDGET s the job may take."
echo "grade.sh: --time-budget $left s, -j $JOBS"

timeout -k 5 $((left + RESERVE / 2)) "$bin" grade "$SUBMISSION" --platform prairielearn \
  --platform-file "$work/results.json" --report-dir "$work/report" --time-budget "$left" -j "$JOBS" \
  "${EXTRA[@]}" > "$work/stdout" 2> "$work/stderr"
status=$?
cat "$work/stdout" "$work/stderr"

if whole_json "$work/results.json"; then
  # Over 1 MB: the images go first (the tests keep their messages), then the outputs.
  if (($(size "$work/results.json") > MAX_BYTES)) && command -v jq > /dev/null; then
    jq -c 'del(.images) | if .tests then .tests |= map(del(.images)) else . end
           | .message = ((.message // "") + " (images left out: the results passed 1 MB)")' \
      "$work/results.json" > "$work/small.json" && mv -f "$work/small.json" "$work/results.json"
  fi
  if (($(size "$work/results.json") > MAX_BYTES)) && command -v jq > /dev/null; then
    jq -c 'del(.output) | if .tests then .tests |= map(del(.output)) else . end' \
      "$work/results.json" > "$work/small.json" && mv -f "$work/small.json" "$work/results.json"
  fi
  if (($(size "$work/results.json") <= MAX_BYTES)); then
    mv -f "$work/results.json" "$RESULTS"
    exit 0
  fi
  fail "its results have $(size "$work/results.json") bytes, more than the 1 MB PrairieLearn takes."
fi
case $status in
  124 | 137) fail "grading did not finish within the question's time ($BUDGET s)." "$(tail -n 20 "$work/stderr")" ;;
  0 | 1) fail "shadecheck finished (exit $status) without writing its results." "$(tail -n 20 "$work/stderr")" ;;
  *) fail "shadecheck stopped with exit status $status before writing its results." "$(tail -n 20 "$work/stderr")" ;;
esac
