#!/usr/bin/env bash
# Gradescope runs this once, as root, while it builds the autograder's image (specs page: "setup.sh
# installs all your dependencies"), on the base image chosen on the Configure Autograder page
# (Ubuntu 22.04 by default). It installs the shadecheck runtime that make-runtime.sh made on
# Debian 12: the Debian-built binary with Debian 12's Mesa (OSMesa, llvmpipe) and every library
# they load, glibc and its loader included, so nothing depends on what the base image ships.
set -euo pipefail
AUTOGRADER_ROOT=${AUTOGRADER_ROOT:-/autograder}
SOURCE=${SOURCE:-$AUTOGRADER_ROOT/source}
PREFIX=${SHADECHECK_PREFIX:-/opt/shadecheck}  # must be the prefix make-runtime.sh was given
BIN_DIR=${BIN_DIR:-/usr/local/bin}

shopt -s nullglob
bundles=("$SOURCE"/shadecheck-runtime-*.tar.gz)
if ((${#bundles[@]} != 1)); then
  echo "setup.sh: expected one shadecheck-runtime-*.tar.gz in $SOURCE, found ${#bundles[@]}" >&2
  exit 1
fi
mkdir -p "$PREFIX"
tar -xzf "${bundles[0]}" -C "$PREFIX"

# The binary's ELF interpreter is PREFIX/lib/ld-linux-x86-64.so.2 (make-runtime.sh set it), so
# /proc/self/exe stays shadecheck itself, which the grader re-executes for each worker. The
# library path reaches OSMesa's own dependencies, which no RUNPATH of the binary covers.
cat > "$BIN_DIR/shadecheck" <<WRAPPER
#!/bin/sh
LD_LIBRARY_PATH=$PREFIX/lib exec $PREFIX/bin/shadecheck "\$@"
WRAPPER
chmod 755 "$BIN_DIR/shadecheck"

# Fail the build, not the students' submissions, when the runtime cannot render here: grade the
# lecture's own directional shader (its machine check renders first).
"$BIN_DIR/shadecheck" --version
check=$(mktemp -d)
if ! (cd "$check" && "$BIN_DIR/shadecheck" grade "$PREFIX/share/shadecheck/shaders" \
  --filter 'directional/*' --report-dir report > log 2>&1); then
  tail -n 30 "$check/log" >&2
  echo "setup.sh: the lecture's directional shader does not pass on this image" >&2
  exit 1
fi
rm -rf "$check"
echo "setup.sh: shadecheck installed in $PREFIX and renders on this image"
