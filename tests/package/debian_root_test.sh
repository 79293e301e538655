#!/usr/bin/env bash
# The .deb and the Gradescope runtime bundle where they claim to run: a minimal Debian 12 root
# (debootstrap --variant=minbase) entered with chroot, in a private mount namespace.
#   1. The .deb (cpack -G DEB from the build folder) installed with apt in a fresh root, so that
#      only its Depends come from Debian's registry; the installed `shadecheck grade` grades the
#      lecture's shaders (full points) and the lecture's with tests/submissions/specular_zeroed's
#      phong.frag (some points, only phong's cases lost), each results file valid for Gradescope
#      (tests/platforms/check_results.py, run outside the root).
#   2. platforms/gradescope/make-runtime.sh run in that root; its bundle unpacked by setup.sh into
#      another fresh root that has no OSMesa, LLVM or the binary's libraries, where every library
#      the bundle's loader resolves must be one of the bundle's own, and run_autograder must
#      grade the same two submissions as in 1.
# The minbase root is debootstrapped once and kept as a tarball under
# ${XDG_CACHE_HOME:-$HOME/.cache}/shadecheck/, named by suite, variant and a hash of the mirror and
# the package list; delete it to start over. apt-get update runs in every root, every time.
#
# Usage: debian_root_test.sh BUILD_DIR SOURCE_DIR
# Needs root, debootstrap, chroot and unshare (util-linux), python3 with jsonschema, and Debian's
# registry (SHADECHECK_DEBIAN_MIRROR, default http://deb.debian.org/debian). Skips (exit 77)
# without root or without debootstrap.
set -euo pipefail

skip() {
  echo "SKIP: $*"
  exit 77
}
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

[ $# -eq 2 ] || { echo "usage: $0 BUILD_DIR SOURCE_DIR" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || skip "debootstrap and chroot need root"
command -v debootstrap > /dev/null || skip "no debootstrap (apt-get install debootstrap)"
for tool in chroot unshare flock findmnt; do
  command -v "$tool" > /dev/null || fail "no $tool"
done
python3 -c 'import jsonschema' 2> /dev/null || fail "check_results.py needs python3-jsonschema"

# Every mount below lives in a mount namespace of this script's own where one can be made: none
# is seen outside, and all go when the script ends, however it ends. Inside a chroot none can
# (unshare cannot make a root that is no mount point private); there the EXIT trap alone unmounts
# them. It unmounts them before anything is deleted in both cases.
if [ -z "${SHADECHECK_PRIVATE_MOUNTS:-}" ]; then
  if unshare --mount --propagation private true 2> /dev/null; then
    SHADECHECK_PRIVATE_MOUNTS=1 exec unshare --mount --propagation private bash "$(realpath "$0")" "$@"
  fi
  echo "no private mount namespace here (unshare -m failed): the EXIT trap unmounts"
fi

build=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
suite=bookworm
mirror=${SHADECHECK_DEBIAN_MIRROR:-http://deb.debian.org/debian}
cache=${XDG_CACHE_HOME:-$HOME/.cache}/shadecheck
work=$(mktemp -d)

# unmount_under DIR: every mount point at or below DIR, deepest first.
unmount_under() {
  findmnt -rn -o TARGET | awk -v dir="$1" 'index($0, dir "/") == 1 || $0 == dir' | sort -r |
    while read -r target; do umount "$target" || umount -l "$target"; done
}
cleanup() {
  unmount_under "$work"
  if findmnt -rn -o TARGET | grep -q "^$work/"; then
    echo "left $work in place: something is still mounted below it" >&2
  else
    rm -rf --one-file-system "$work"
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

step() { echo "[$((SECONDS / 60))m$((SECONDS % 60))s] $*"; }

# base_tarball VARIANT [PACKAGE...]: the cached tarball of `debootstrap --variant=VARIANT
# --include=PACKAGES` of $suite, made first if there is none. Concurrent runs wait on a lock.
base_tarball() {
  local variant=$1
  shift
  local key include tarball tmp
  key=$(printf '%s\n' "$mirror" "$@" | sha256sum | cut -c1-12)
  include=$(IFS=,; echo "$*")
  tarball=$cache/debootstrap-$suite-$variant-$key.tar
  mkdir -p "$cache"
  exec 9> "$tarball.lock"
  flock 9
  if [ ! -s "$tarball" ]; then
    step "no $tarball yet: debootstrap --variant=$variant $suite from $mirror (minutes)" >&2
    tmp=$(mktemp -d "$cache/debootstrap.XXXXXX")
    if ! debootstrap --variant="$variant" ${include:+--include="$include"} "$suite" "$tmp/root" \
      "$mirror" > "$tmp/log" 2>&1; then
      tail -n 20 "$tmp/log" >&2
      unmount_under "$tmp"
      rm -rf --one-file-system "$tmp"
      fail "debootstrap --variant=$variant $suite $mirror failed (is the registry reachable?)"
    fi
    tar --numeric-owner -C "$tmp/root" -cf "$tarball.tmp" .
    mv "$tarball.tmp" "$tarball"
    unmount_under "$tmp"
    rm -rf --one-file-system "$tmp"
  fi
  exec 9>&-
  printf '%s' "$tarball"
}

# new_root DIR TARBALL: DIR unpacked from TARBALL, with /proc and /dev, this machine's resolver,
# and the sources a Debian 12 machine has.
new_root() {
  local root=$1
  mkdir -p "$root"
  tar --numeric-owner -C "$root" -xpf "$2"
  mount -t proc proc "$root/proc"
  mount --bind /dev "$root/dev"
  cp -L /etc/resolv.conf "$root/etc/resolv.conf"
  cat > "$root/etc/apt/sources.list" <<EOF
deb $mirror $suite main
deb $mirror $suite-updates main
deb http://deb.debian.org/debian-security $suite-security main
EOF
}

# in_root ROOT COMMAND...: COMMAND under chroot, in an environment of its own.
in_root() {
  local root=$1
  shift
  chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 DEBIAN_FRONTEND=noninteractive \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "$@"
}

# packages ROOT: the packages installed in ROOT, one a line, sorted.
packages() {
  in_root "$1" dpkg-query -W -f='${db:Status-Abbrev} ${Package}\n' | awk '$1 == "ii" { print $2 }' | sort
}

# check_grade ROOT NAME FILE HOW: grading submission NAME wrote FILE (inside ROOT); HOW says how
# the grading ended. The file must be valid for Gradescope, its score full for `correct`, and for
# `wrong` above 0 and below full, with every failed test one of phong's (its tags name the shader).
check_grade() {
  local root=$1 name=$2 file=$1$3 problems verdict
  [ -s "$file" ] || fail "$name: no results file $3 in $root ($4)"
  problems=$(python3 "$source_dir/tests/platforms/check_results.py" gradescope "$file" 2>&1) ||
    fail "$name: $3 is not a valid Gradescope results file: $problems"
  verdict=$(python3 - "$name" "$file" <<'EOF'
import json, sys
name, path = sys.argv[1], sys.argv[2]
doc = json.load(open(path, encoding="utf-8"))
tests = doc.get("tests", [])
most = sum(t.get("max_score", 0) for t in tests)
share = doc["score"] / most if most else 0
failed = [t for t in tests if t.get("status") == "failed"]
others = [t["name"] for t in failed if "phong" not in t.get("tags", [])]
ok = abs(share - 1) < 1e-6 if name == "correct" else 0 < share < 1 - 1e-6 and failed and not others
summary = f"score {doc['score']:g} of {most:g}, {len(failed)} of {len(tests)} tests failed"
print("ok" if ok else "bad", summary + (" (not phong: " + ", ".join(others[:5]) + ")" if others else ""))
EOF
  )
  [ "${verdict%% *}" = ok ] || fail "$name: ${verdict#* }"
  echo "  $name: ${verdict#* } ($4)"
}

subs=$work/submissions
mkdir -p "$subs/correct" "$subs/wrong"
cp "$source_dir"/shaders/*.vert "$source_dir"/shaders/*.frag "$subs/correct/"
cp "$subs"/correct/* "$subs/wrong/"
cp "$source_dir"/tests/submissions/specular_zeroed/phong.frag "$subs/wrong/"

step "cpack -G DEB from $build"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/cpack" > "$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; fail "cpack -G DEB failed"; }
debs=("$work"/cpack/shadecheck_*.deb)
[ -f "${debs[0]}" ] || fail "cpack wrote no shadecheck_*.deb"
deb=$(basename "${debs[0]}")
echo "  $deb, Depends: $(dpkg-deb -f "${debs[0]}" Depends)"

tarball=$(base_tarball minbase)
step "root of $(basename "$tarball")"

# 1. The .deb, its Depends from the registry.
deb_root=$work/deb-root
new_root "$deb_root" "$tarball"
cp "${debs[0]}" "$deb_root/tmp/$deb"
packages "$deb_root" > "$work/packages-before"
step "apt-get install /tmp/$deb in the minimal root"
{ in_root "$deb_root" apt-get update -q &&
  in_root "$deb_root" apt-get install -y -q --no-install-recommends "/tmp/$deb"; } \
  > "$work/apt.log" 2>&1 ||
  { tail -n 30 "$work/apt.log" >&2; fail "apt-get could not install $deb in a minimal Debian 12 root"; }
added=$(packages "$deb_root" | comm -13 "$work/packages-before" -)
echo "  added $(wc -l <<< "$added") packages: $(tr '\n' ' ' <<< "$added")"
grep -Fxq libosmesa6 <<< "$added" || fail "installing $deb did not bring libosmesa6"

mkdir -p "$deb_root/srv/grading"
cp -R "$subs" "$deb_root/srv/grading/"
for name in correct wrong; do
  step "shadecheck grade $name in the minimal root with the .deb"
  status=0
  in_root "$deb_root" sh -c 'cd /srv/grading && exec "$@"' sh shadecheck grade \
    "/srv/grading/submissions/$name" --platform gradescope --platform-file "/srv/grading/$name.json" \
    --report-dir "/srv/grading/$name-report" -j 1 > "$work/grade-$name.log" 2>&1 || status=$?
  expected=0
  [ "$name" = wrong ] && expected=1
  [ "$status" -eq "$expected" ] || {
    tail -n 20 "$work/grade-$name.log" >&2
    fail "$name: shadecheck grade exited $status, not $expected"
  }
  check_grade "$deb_root" "$name" "/srv/grading/$name.json" "grade exited $status"
done

# 2. The Gradescope runtime, made where the .deb is installed, run where nothing of it is.
step "platforms/gradescope/make-runtime.sh in the root with the .deb"
mkdir -p "$deb_root/tmp/runtime"
cp "$source_dir/platforms/gradescope/make-runtime.sh" "$deb_root/tmp/"
in_root "$deb_root" bash /tmp/make-runtime.sh "/tmp/$deb" /tmp/runtime \
  > "$work/make-runtime.log" 2>&1 ||
  { tail -n 30 "$work/make-runtime.log" >&2; fail "make-runtime.sh failed in a minimal Debian 12 root"; }
bundles=("$deb_root"/tmp/runtime/shadecheck-runtime-*.tar.gz)
[ -f "${bundles[0]}" ] || fail "make-runtime.sh wrote no shadecheck-runtime-*.tar.gz"
echo "  $(basename "${bundles[0]}"), $(du -h "${bundles[0]}" | cut -f1)"

bundle_root=$work/bundle-root
new_root "$bundle_root" "$tarball"
present=$(packages "$bundle_root" |
  grep -E '^(libosmesa6|libllvm|libpng|libtomlplusplus|libopenexr)' || true)
[ -z "$present" ] || fail "the root for the bundle already has $(tr '\n' ' ' <<< "$present")"
autograder=$bundle_root/autograder
mkdir -p "$autograder/source" "$autograder/results"
cp "$source_dir/platforms/gradescope/setup.sh" "$source_dir/platforms/gradescope/run_autograder" \
  "${bundles[0]}" "$autograder/source/"
step "setup.sh in a minimal root without the .deb's dependencies"
in_root "$bundle_root" bash /autograder/source/setup.sh > "$work/setup.log" 2>&1 ||
  { tail -n 30 "$work/setup.log" >&2; fail "setup.sh failed in a minimal Debian 12 root"; }

# Every library the binary and the bundle's libraries need, with setup.sh's library path, must be
# the bundle's: one taken from the root would be missing on another base image. The binary is
# traced as it starts (its own ELF interpreter); each library is listed by the bundle's loader.
prefix=/opt/shadecheck
listing=$(in_root "$bundle_root" sh -c 'cd "$1" || exit 1
  echo "== bin/shadecheck"
  LD_TRACE_LOADED_OBJECTS=1 LD_LIBRARY_PATH="$1/lib" bin/shadecheck || exit 1
  for file in lib/*.so*; do
    case $file in lib/ld-linux*) continue ;; esac
    echo "== $file" && "$1/lib/ld-linux-x86-64.so.2" --library-path "$1/lib" --list "$file" || exit 1
  done' sh "$prefix") || fail "the bundle's libraries could not be listed: $listing"
outside=$(awk -v lib="$prefix/lib/" '/^== / { file = $2; next }
  $2 == "=>" && index($3, lib) != 1 { print "  " file ": " $1 " => " $3; next }
  $2 != "=>" && $1 ~ /^\// && index($1, lib) != 1 { print "  " file ": " $1 }' <<< "$listing")
grep -q '^== lib/libOSMesa' <<< "$listing" || fail "the bundle has no libOSMesa"
[ -z "$outside" ] || fail "the bundle loads libraries from outside $prefix/lib:
$outside"
echo "  every library the bundle loads is under $prefix/lib"

for name in correct wrong; do
  step "run_autograder on $name in the root with the bundle"
  rm -rf "$autograder/submission" "$autograder/results/results.json"
  cp -R "$subs/$name" "$autograder/submission"
  log=$work/autograder-$name.log
  in_root "$bundle_root" bash /autograder/source/run_autograder > "$log" 2>&1 ||
    { tail -n 20 "$log" >&2; fail "$name: run_autograder failed"; }
  grep -q '"tests"' "$autograder/results/results.json" || {
    tail -n 20 "$log" >&2
    fail "$name: run_autograder wrote its own score-0 file, not shadecheck's results"
  }
  check_grade "$bundle_root" "$name" /autograder/results/results.json "by run_autograder"
done
step "done"
