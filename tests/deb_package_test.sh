#!/usr/bin/env bash
# `cpack -G DEB` makes a package that works unpacked anywhere: dpkg -x into a
# scratch root, then its fcstudy runs (--version, a classify), its Python
# module imports and classifies, and a find_package(fcstudy) project builds
# and runs against it. Usage: SOURCE_DIR BUILD_DIR [PYTHON]
set -u
src=$1
build=$2
python=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
. "$here/cli_check_lib.sh"

(cd "$build" && cpack -G DEB -B "$tmp/pkg" >"$tmp/cpack.log" 2>&1)
check "cpack -G DEB runs" test $? -eq 0 || cat "$tmp/cpack.log"
deb=$(ls "$tmp"/pkg/*.deb 2>/dev/null | head -n 1)
check "a .deb is made" test -n "$deb"
depends=$(dpkg-deb -f "$deb" Depends)
check "it declares its runtime libraries" bash -c '[[ "$1" == *libgmp* && "$1" == *libqhull* && "$1" == *libglpk* ]]' _ "$depends"
check "and the build dependencies of its headers" bash -c '[[ "$1" == *libcgal-dev* ]]' _ "$depends"
dpkg -x "$deb" "$tmp/root"
bin=$tmp/root/usr/bin/fcstudy
run --version
check "fcstudy --version" bash -c '[[ "$1" == fcstudy\ * ]]' _ "$out"
printf '0 2 0 -2  -2 -1 2 1  2 -1 -2 1  1/2\n0 0 0 1  1 0 0 1  3 0 0 1  1/2\n' >"$tmp/two.grasps"
run classify "$tmp/two.grasps"
check "classify" test "$status $out" = "0 1
0"
check "headers and the CMake config are in it" test -f "$tmp/root/usr/include/fcstudy/kernels/force_closure.hpp" \
  -a -f "$tmp/root/usr/lib/cmake/fcstudy/fcstudyConfig.cmake"
if [ -n "$python" ]; then
  module=$(find "$tmp/root/usr/lib" -name 'fcstudy*.so' | head -n 1)
  check "the Python module is in it" test -n "$module"
  v=$(cd "$tmp" && PYTHONPATH=$(dirname "$module") "$python" -c \
      'import fcstudy; print(fcstudy.read_grasps("two.grasps")["line"].tolist(), fcstudy.__file__.startswith("'"$tmp"'"))')
  check "it imports from the unpacked root" test "$v" = "[1, 2] True"
fi
cmake -S "$src/tests/install_consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$tmp/root/usr" \
      -DCMAKE_BUILD_TYPE=Release >"$tmp/consumer.log" 2>&1 && cmake --build "$tmp/consumer" >>"$tmp/consumer.log" 2>&1
check "a find_package(fcstudy) project builds against it" test $? -eq 0 || tail -20 "$tmp/consumer.log"
check "and runs" test "$("$tmp/consumer/consumer" 2>/dev/null)" = "1"
check "it found the unpacked config" grep -q "$tmp/root/usr/lib/cmake/fcstudy" "$tmp/consumer/CMakeCache.txt"
finish "deb package"
