#!/usr/bin/env bash
# The grading step of .github/workflows/classroom.yml. It writes what GitHub Classroom's reporter
# action reads (classroom-resources/autograding-grading-reporter: base64 of the runner's result JSON
# in the step output `result`, which the workflow passes on as SHADECHECK_RESULTS) and a Markdown
# summary for the run's page ($GITHUB_STEP_SUMMARY). Whatever happens it leaves a valid result:
# shadecheck writes it, and when shadecheck does not (not installed, crashed, killed, out of time,
# too large for the reporter) this script writes one with status error, score 0 and why.
#
# Every path is an environment variable with Actions' default, so a test can run it under a
# temporary root (tests/platforms/platform_setups_test.sh).
set -u
GITHUB_WORKSPACE=${GITHUB_WORKSPACE:-$PWD}
SUBMISSION=${SHADECHECK_SUBMISSION:-$GITHUB_WORKSPACE}  # the student's repository
RESULT=${RESULT:-${RUNNER_TEMP:-/tmp}/shadecheck-result.json}
GITHUB_OUTPUT=${GITHUB_OUTPUT:-/dev/null}
GITHUB_STEP_SUMMARY=${GITHUB_STEP_SUMMARY:-/dev/null}
SHADECHECK=${SHADECHECK:-shadecheck}
BUDGET=${SHADECHECK_BUDGET:-600}       # below the job's timeout-minutes
RESERVE=${SHADECHECK_RESERVE:-60}
JOBS=${SHADECHECK_JOBS:-$(nproc 2> /dev/null || echo 1)}
MAX_SCORE=${SHADECHECK_MAX_SCORE:-100}  # the fallback's max_score: the rubric's total (lecture: 100)
RUNNER_ID=shadecheck                    # the step's id; the reporter reads SHADECHECK_RESULTS
ENV_STRING_MAX=131072                   # Linux's limit on one "NAME=value" environment string
read -r -a EXTRA <<< "${SHADECHECK_ARGS:-}"

start=$(date +%s)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$(dirname "$RESULT")"

json_string() {  # printable ASCII only (stderr may hold any bytes), escaped
  local s
  s=$(printf '%s' "$1" | LC_ALL=C tr -cd '\11\12\40-\176')
  s=${s//\\/\\\\}; s=${s//\"/\\\"}; s=${s//$'\t'/\\t}; s=${s//$'\n'/\\n}
  printf '"%s"' "$s"
}

whole_json() {  # jq is installed by the workflow; python3 or the outer braces where it is not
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

encoded_fits() {  # the reporter's step gets the result as one environment variable
  local length
  length=$(base64 -w0 < "$1" | wc -c)
  ((${#RUNNER_ID} + 9 + length + 1 <= ENV_STRING_MAX))
}

publish() {  # the step output, then the summary (shadecheck's if it wrote one)
  printf 'result=%s\n' "$(base64 -w0 < "$RESULT")" >> "$GITHUB_OUTPUT"
  if [ -s "${1:-}" ]; then
    cat "$1" >> "$GITHUB_STEP_SUMMARY"
  elif command -v jq > /dev/null; then
    jq -r '([.tests[].score] | add) as $total
      | "## shadecheck: \($total) of \(.max_score) points\n",
        "\([.tests[] | select(.status == "pass")] | length) of \(.tests | length) cases passed.\n",
        (if any(.tests[]; .status != "pass") then
           "| case | status | points | message |\n| --- | --- | --- | --- |",
           (.tests[] | select(.status != "pass")
            | "| \(.name | gsub("[|]"; "\\|")) | \(.status) | \(.score) | \((.message // "") | gsub("[|]"; "\\|") | gsub("\n"; " ")) |")
         else empty end)' "$RESULT" >> "$GITHUB_STEP_SUMMARY"
  else
    printf '## shadecheck\n\nThe result is in the log of the step "shadecheck".\n' >> "$GITHUB_STEP_SUMMARY"
  fi
}

fail() {
  local why=$1 detail=${2:-}
  printf '{"version": 1, "status": "error", "max_score": %s, "tests": [{"name": "shadecheck", "status": "error", "score": 0, "message": %s, "test_code": "", "filename": "", "line_no": 0, "duration": %d}]}\n' \
    "$MAX_SCORE" "$(json_string "shadecheck could not grade this commit: $why")" "$(($(date +%s) - start))" \
    > "$RESULT.tmp" && mv -f "$RESULT.tmp" "$RESULT"
  publish
  { printf '## shadecheck could not grade this commit\n\n%s\n' "$why"
    [ -n "$detail" ] && printf '\n```\n%s\n```\n' "$detail"; } >> "$GITHUB_STEP_SUMMARY"
  echo "grade.sh: $why" >&2
  [ -n "$detail" ] && printf '%s\n' "$detail" >&2
  exit 0
}

bin=$(command -v "$SHADECHECK") || fail "the shadecheck program is not installed ('$SHADECHECK' is not on PATH): see the step that installs it."
[ -d "$SUBMISSION" ] || fail "the submission folder $SUBMISSION does not exist."
cd "$work" || fail "cannot enter a temporary folder."

# grade fits the cases into what is left of the budget (--time-budget: each case's timeout
# is its share), so even a shader that loops on every case ends before the platform's limit.
left=$((BUDGET - RESERVE - ($(date +%s) - start)))
((left > 0)) || fail "no time left to grade within the $BUDGET s the job may take."
echo "grade.sh: --time-budget $left s, -j $JOBS"

timeout -k 5 $((left + RESERVE / 2)) "$bin" grade "$SUBMISSION" --platform classroom \
  --platform-file "$work/result.json" --report-dir "$work/report" --time-budget "$left" -j "$JOBS" \
  "${EXTRA[@]}" > "$work/stdout" 2> "$work/stderr"
status=$?
cat "$work/stdout" "$work/stderr"

if whole_json "$work/result.json"; then
  # Too long for one environment variable: shorten the messages (the report has them whole).
  if ! encoded_fits "$work/result.json" && command -v jq > /dev/null; then
    jq -c '.tests |= map(.message = ((.message // "") | .[0:160]) | del(.test_code))' \
      "$work/result.json" > "$work/short.json" && mv -f "$work/short.json" "$work/result.json"
  fi
  if encoded_fits "$work/result.json"; then
    mv -f "$work/result.json" "$RESULT"
    publish "$work/result.md"
    exit 0
  fi
  fail "its result is too large for the reporter's environment variable ($ENV_STRING_MAX bytes)."
fi
case $status in
  124 | 137) fail "grading did not finish within $BUDGET s." "$(tail -n 20 "$work/stderr")" ;;
  0 | 1) fail "shadecheck finished (exit $status) without writing its result." "$(tail -n 20 "$work/stderr")" ;;
  *) fail "shadecheck stopped with exit status $status before writing its result." "$(tail -n 20 "$work/stderr")" ;;
esac
