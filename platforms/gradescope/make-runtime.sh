#!/usr/bin/env bash
# Makes shadecheck-runtime-VERSION-amd64.tar.gz for setup.sh: the project's Debian 12 package
# (cpack -G DEB) installed on Debian 12, with every shared library the binary and OSMesa load
# copied beside it, Debian 12's glibc and dynamic loader included, and the binary's interpreter
# pointed at that loader. Run it on Debian 12 as root; a throwaway container is best:
#   docker run --rm -v "$PWD":/w -w /w debian:12 platforms/gradescope/make-runtime.sh shadecheck_0.1.0_amd64.deb
# It installs into PREFIX (default /opt/shadecheck; setup.sh must be given the same) and packs it.
set -euo pipefail
deb=$(realpath "$1")
out=$(realpath "${2:-.}")
PREFIX=${SHADECHECK_PREFIX:-/opt/shadecheck}
. /etc/os-release
[ "$ID:$VERSION_ID" = "debian:12" ] || { echo "make-runtime.sh: run it on Debian 12, not $PRETTY_NAME" >&2; exit 1; }

apt-get update -q
apt-get install -y -q --no-install-recommends "$deb" patchelf  # the .deb pulls libosmesa6
rm -rf "$PREFIX"
mkdir -p "$PREFIX/bin" "$PREFIX/lib" "$PREFIX/share"
cp /usr/bin/shadecheck "$PREFIX/bin/"
cp -a /usr/share/shadecheck "$PREFIX/share/"  # the lecture suite, found at ../share/shadecheck

# The closure of what the binary links and what it dlopens (OSMesa; harness/render).
osmesa=$(ldconfig -p | awk '$1 == "libOSMesa.so.8" { print $NF; exit }')
[ -n "$osmesa" ] || { echo "make-runtime.sh: libOSMesa.so.8 is not installed" >&2; exit 1; }
for library in $( (ldd /usr/bin/shadecheck; ldd "$osmesa") | awk '$2 == "=>" && $3 ~ /^\// { print $3 }' | sort -u) "$osmesa"; do
  cp -L "$library" "$PREFIX/lib/"
done
cp -L /lib64/ld-linux-x86-64.so.2 "$PREFIX/lib/"
patchelf --set-interpreter "$PREFIX/lib/ld-linux-x86-64.so.2" --set-rpath '$ORIGIN/../lib' "$PREFIX/bin/shadecheck"

# The bundle must run on its own libraries: an empty environment, only its library path.
check=$(mktemp -d)
(cd "$check" && env -i LD_LIBRARY_PATH="$PREFIX/lib" "$PREFIX/bin/shadecheck" grade \
  "$PREFIX/share/shadecheck/shaders" --filter 'directional/*' --report-dir report > log 2>&1) ||
  { tail -n 30 "$check/log" >&2; echo "make-runtime.sh: the bundle does not grade" >&2; exit 1; }
version=$("$PREFIX/bin/shadecheck" --version | awk 'NR == 1 { print $2 }')
tar -czf "$out/shadecheck-runtime-$version-amd64.tar.gz" -C "$PREFIX" .
echo "wrote $out/shadecheck-runtime-$version-amd64.tar.gz ($(du -h "$out/shadecheck-runtime-$version-amd64.tar.gz" | cut -f1)) for PREFIX $PREFIX"
