#!/usr/bin/env bash
# The CMake package (cmake/shadecheckConfig.cmake.in, cmake/shadecheckAddTests.cmake) used by a
# project outside the source tree (tests/package/consumer/): the build installed into a
# temporary prefix, which is then moved (the package must find everything relative to itself);
# the consumer configured against it, built, and its ctest run. The consumer makes one test per
# case of the installed examples suite twice: as shipped ("suite:" tests, which must all pass)
# and with the suite's deliberately wrong glossy.frag first ("mine:" tests: exactly the glossy
# cases must fail). Test names, labels and the failing ids are checked against the case files.
# Usage: cmake_consumer_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail

build=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# Installed, then moved: nothing may point at the place it was installed to.
cmake --install "$build" --prefix "$work/installed" > "$work/install.log" 2>&1 ||
  { cat "$work/install.log" >&2; fail "cmake --install failed"; }
mv "$work/installed" "$work/prefix"
prefix=$work/prefix
suite=$prefix/share/shadecheck/examples/shading-basics
for file in lib/cmake/shadecheck/shadecheckConfig.cmake \
  lib/cmake/shadecheck/shadecheckConfigVersion.cmake \
  share/shadecheck/examples/shading-basics/README.md \
  share/shadecheck/examples/shading-basics/wrong/glossy.frag; do
  [ -f "$prefix/$file" ] || fail "the installed prefix lacks $file"
done
consumer_src=$source_dir/tests/package/consumer

# Bad input: a SUITE folder that does not exist is named when the consumer is configured.
missing=$work/no-such-suite
if cmake -S "$consumer_src" -B "$work/bad" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCONSUMER_SUITE="$missing" > "$work/bad.log" 2>&1; then
  fail "configuring with a missing SUITE folder succeeded"
fi
# (CMake wraps a message's lines at spaces.)
tr -s ' \n' '  ' < "$work/bad.log" | grep -Fq "SUITE folder $missing does not exist" ||
  { cat "$work/bad.log" >&2; fail "the configure error does not name $missing"; }

# The consumer: the suite as shipped, and again with the wrong glossy.frag in front.
consumer=$work/consumer
cmake -S "$consumer_src" -B "$consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCONSUMER_SHADERS="$suite/wrong" > "$work/configure.log" 2>&1 ||
  { cat "$work/configure.log" >&2; fail "configuring the consumer failed"; }
grep -Fxq "shadecheck_DIR:PATH=$prefix/lib/cmake/shadecheck" "$consumer/CMakeCache.txt" ||
  fail "find_package did not take shadecheck from $prefix: $(grep shadecheck_DIR "$consumer/CMakeCache.txt")"
cmake --build "$consumer" > "$work/build.log" 2>&1 ||
  { cat "$work/build.log" >&2; fail "building the consumer (finding the cases) failed"; }
cd "$consumer"

# ctest -N: the test names, one a line. ARGS: more ctest options.
test_names() {
  ctest -N "$@" | sed -n 's/^ *Test *#[0-9]*: //p' | sort
}
# The shader of case id $1, from its case file (a sweep's id is the file's stem and [values]).
shader_of() {
  local stem=${1%%\[*}
  sed -n 's/^shader *= *"\([^"]*\)".*/\1/p' "$suite/cases/$stem.toml"
}

# Every case file gives a test of each prefix, and the tests are exactly the ids the installed
# shadecheck lists for the suite.
names=$(test_names)
case_files=$(cd "$suite/cases" && find . -name '*.toml' ! -name rubric.toml \
  ! -name expectations.toml | sed 's|^\./||; s|\.toml$||' | sort)
[ -n "$case_files" ] || fail "no case files in $suite/cases"
for prefix_name in suite mine; do
  for stem in $case_files; do
    grep -Eq "^$prefix_name:$stem(\[|$)" <<< "$names" ||
      fail "no test $prefix_name:$stem for $suite/cases/$stem.toml; the tests: $names"
  done
done
ids=$("$prefix/bin/shadecheck" list --ids --suite "$suite" | sort)
expected=$( (sed 's/^/mine:/' <<< "$ids"; sed 's/^/suite:/' <<< "$ids") | sort)
[ "$names" = "$expected" ] || fail "the tests are not the listed ids: $(diff <(echo "$expected") <(echo "$names") || true)"
count=$(wc -l <<< "$ids")
echo "$count cases of $suite, $(wc -l <<< "$names") tests"

# Labels: ctest -L SHADER selects that shader's cases, of both prefixes, and nothing else.
for shader in sun glossy; do
  labelled=$(test_names -L "^$shader\$")
  [ -n "$labelled" ] || fail "ctest -L $shader selects nothing"
  want=$(while read -r name; do
    if [ "$(shader_of "${name#*:}")" = "$shader" ]; then echo "$name"; fi
  done <<< "$names" | sort)
  [ "$labelled" = "$want" ] || fail "ctest -L $shader selects $labelled, not $want"
done

# The run: the shipped shaders pass every case; the wrong glossy.frag fails exactly the glossy
# cases, and ctest names each of them.
status=0
ctest -j2 --output-on-failure > "$work/ctest.log" 2>&1 || status=$?
[ "$status" -ne 0 ] || { cat "$work/ctest.log" >&2; fail "ctest passed with the wrong glossy.frag"; }
failed=$(sed -n 's/^[[:space:]]*[0-9]* - \(.*\) (Failed)$/\1/p' "$work/ctest.log" | sort)
want_failed=$(while read -r name; do
  if [[ $name == mine:* ]] && [ "$(shader_of "${name#mine:}")" = glossy ]; then echo "$name"; fi
done <<< "$names" | sort)
[ -n "$want_failed" ] || fail "the suite has no glossy case"
[ "$failed" = "$want_failed" ] ||
  { cat "$work/ctest.log" >&2; fail "the failing tests are $failed, not the glossy ones: $want_failed"; }
total=$(wc -l <<< "$names")
grep -Eq "tests passed, $(wc -l <<< "$failed") tests failed out of $total\$" "$work/ctest.log" ||
  { cat "$work/ctest.log" >&2; fail "ctest's summary is not $(wc -l <<< "$failed") failed of $total"; }
# Each failing test's own output names its case, and its report is in its own folder.
while read -r name; do
  id=${name#mine:}
  grep -E '^FAIL ' "$work/ctest.log" | grep -Fq " $id " ||
    fail "ctest's output has no FAIL line naming $id"
  grep -Fq 'failure' "shadecheck-report/$name/junit.xml" ||
    fail "shadecheck-report/$name/junit.xml records no failure"
done <<< "$failed"
echo "with the wrong glossy.frag: $(wc -l <<< "$failed") of $total tests failed, the glossy ones:"
sed 's/^/  /' <<< "$failed"
