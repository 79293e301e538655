#!/usr/bin/env bash
# The Debian package (cmake/shadecheck_package.cmake): `cpack -G DEB` from the build folder, its
# Depends and file list, and its binary, unpacked into a temporary root, running the suite from
# there in a working folder outside the source tree.
# Usage: deb_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail

build=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/cpack" > "$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; fail "cpack -G DEB failed"; }
debs=("$work"/cpack/shadecheck_*.deb)
[ -f "${debs[0]}" ] || fail "cpack wrote no shadecheck_*.deb: $(ls "$work/cpack")"
deb=${debs[0]}
echo "package: $(basename "$deb")"

# Depends: what the binary links (dpkg-shlibdeps) and what it opens at run time (OSMesa).
info=$(dpkg-deb -I "$deb")
depends=$(sed -n 's/^ Depends: //p' <<< "$info")
echo "Depends: $depends"
names=$(sed -e 's/ ([^)]*)//g' -e 's/, /\n/g' <<< "$depends")  # one package name a line
for package in libosmesa6 libpng16-16 libtomlplusplus3 libopenexr-3-1-30 libstdc++6 libc6; do
  grep -Fxq "$package" <<< "$names" || fail "Depends lacks $package"
done

# The file list: the binary, the lecture suite with its binding files and rubric, the docs, the
# example suite and the CMake package (find_package(shadecheck), docs/using.md).
list=$(dpkg-deb -c "$deb" | awk '{print $NF}')
for file in ./usr/bin/shadecheck ./usr/share/shadecheck/shaders/ambient.vert \
  ./usr/share/shadecheck/shaders/ambient.frag ./usr/share/shadecheck/shaders/ambient.toml \
  ./usr/share/shadecheck/shaders/fixed/ ./usr/share/shadecheck/cases/ambient/basic.toml \
  ./usr/share/shadecheck/cases/rubric.toml ./usr/share/doc/shadecheck/README.md \
  ./usr/share/doc/shadecheck/report.md ./usr/share/doc/shadecheck/using.md \
  ./usr/share/shadecheck/examples/shading-basics/README.md \
  ./usr/share/shadecheck/examples/shading-basics/shaders/glossy.toml \
  ./usr/share/shadecheck/examples/shading-basics/cases/sun/head_on.toml \
  ./usr/share/shadecheck/examples/golden-toon/cases/toon/cap.golden.exr \
  ./usr/lib/cmake/shadecheck/shadecheckConfig.cmake \
  ./usr/lib/cmake/shadecheck/shadecheckConfigVersion.cmake \
  ./usr/lib/cmake/shadecheck/shadecheckAddTests.cmake \
  ./usr/lib/cmake/shadecheck/shadecheckDiscoverTests.cmake; do
  grep -Fxq "$file" <<< "$list" || fail "the package lacks $file"
done
[ "$(grep -c '^\./usr/share/shadecheck/shaders/[a-z_]*\.vert$' <<< "$list")" -ge 10 ] ||
  fail "the package has fewer than ten lecture vertex shaders"

# Unpacked, with one case that only the unpacked suite has: a run that finds it read
# ROOT/usr/share/shadecheck, not the source tree the binary was built from. Where a mount
# namespace can be made, an empty tmpfs hides the source tree from the run as well.
root=$work/root
dpkg-deb -x "$deb" "$root"
data=$root/usr/share/shadecheck
cp "$data/cases/ambient/basic.toml" "$data/cases/ambient/only_installed.toml"
mkdir "$work/cwd" "$work/probe"
hide=()
if unshare --user --map-root-user --mount mount -t tmpfs none "$work/probe" 2> /dev/null; then
  hide=(unshare --user --map-root-user --mount sh -c 'mount -t tmpfs none "$0" && exec "$@"'
    "$source_dir")
  echo "the source tree is hidden from the run (an empty tmpfs over it)"
else
  echo "no mount namespace here: the source tree stays reachable; only_installed shows the data's origin"
fi
cd "$work/cwd"
status=0
"${hide[@]}" "$root/usr/bin/shadecheck" run --filter 'ambient/*' > run.log 2>&1 || status=$?
[ "$status" -eq 0 ] || { cat run.log >&2; fail "the unpacked shadecheck run exited $status"; }
report=shadecheck-report/report.json
[ -s "$report" ] || fail "no $report in the working folder (the default report folder)"
for id in ambient/basic ambient/only_installed; do
  grep -q "\"$id\"" "$report" || fail "$report lacks case $id"
done
real_data=$(cd "$data" && pwd -P)
grep -Fq "\"path\": \"$real_data/cases/ambient/only_installed.toml\"" "$report" ||
  fail "$report does not name the case file under $real_data"
grep -Eq "^PASS +ambient/only_installed " run.log || fail "run.log lacks PASS ambient/only_installed"
echo "the unpacked shadecheck ran $(grep -c '^PASS ' run.log) ambient cases from $root"

# The installed golden example: its recorded images reproduce, and its edited shader fails them.
toon=$data/examples/golden-toon
"$root/usr/bin/shadecheck" run --suite "$toon" --report-dir golden > golden.log 2>&1 ||
  { cat golden.log >&2; fail "the installed golden-toon suite does not pass"; }
grep -q '"golden": true' golden/report.json || fail "golden/report.json marks no case golden"
status=0
"$root/usr/bin/shadecheck" run --suite "$toon" --shaders "$toon/edited" --shaders "$toon/shaders" \
  --report-dir edited > edited.log 2>&1 || status=$?
[ "$status" -eq 1 ] && grep -q '^0 passed, 3 failed' edited.log ||
  { cat edited.log >&2; fail "golden-toon's edited shader does not fail its 3 cases (exit $status)"; }
echo "the installed golden-toon suite passes, and fails its 3 cases with the edited shader"

# The CMake package of the unpacked root: found under ROOT/usr, it names the unpacked binary,
# which lists the unpacked example suite (tests/package/cmake_consumer_test.sh runs the cases).
cmake -S "$source_dir/tests/package/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$root/usr" \
  > "$work/consumer.log" 2>&1 && cmake --build "$work/consumer" >> "$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log" >&2; fail "the consumer project does not build against $root/usr"; }
consumer_tests=$(ctest --test-dir "$work/consumer" -N | sed -n 's/^ *Test *#[0-9]*: //p')
grep -q '^suite:sun/head_on$' <<< "$consumer_tests" ||
  fail "the consumer built against the unpacked root has no test suite:sun/head_on: $consumer_tests"
grep -Fq "$root/usr/bin/shadecheck" "$work/consumer/shadecheck_tests_1_tests.cmake" ||
  fail "the consumer's tests do not run $root/usr/bin/shadecheck"
echo "the unpacked CMake package gave $(wc -l <<< "$consumer_tests") tests"
