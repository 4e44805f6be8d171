# cmake --install into a temporary prefix, then use it as a tool outside the tree would: the
# installed command, a CMake project built with find_package(appear) against the prefix only
# (an OIIO filter on an ImageBuf and a ManifoldTransform; its pixels must equal the command's),
# a program built with pkg-config alone, and stock oiiotool reading a .cmf through the installed
# plugin folder.
source "$(dirname "$0")/lib.sh"
: "${APPEAR_BUILD:?APPEAR_BUILD must name the build folder}"
lemon=$(need_sample lemon.png)
P="$T/prefix dir"  # a space in the prefix, as users have
cmake --install "$APPEAR_BUILD" --prefix "$P" >"$T/install.log" || fail "cmake --install: $(tail -5 "$T/install.log")"

# The layout docs/install.md promises.
for f in bin/appear lib/cmake/appear/appearConfig.cmake lib/cmake/appear/appearConfigVersion.cmake \
  lib/pkgconfig/appear.pc lib/pkgconfig/appear-oiio.pc lib/pkgconfig/appear-ocio.pc \
  lib/appear/oiio-plugins/cmf.imageio.so share/appear/appear-env.sh \
  include/appear/manifold/manifold.h include/appear/oiio/white_balance.h \
  include/appear/ocio/ManifoldTransform.h include/appear/files/cmf_format.h; do
  [[ -e "$P/$f" ]] || fail "the install lacks $f"
done
for lib in util image color manifold subspace balance scene render files oiio ocio ocio_gpu openmesh; do
  [[ -e "$P/lib/libappear_$lib.so" ]] || fail "the install lacks libappear_$lib.so"
done
[[ -z "$(find "$P" -name '*.a')" ]] || fail "static archives installed: $(find "$P" -name '*.a')"
[[ -z "$(find "$P/include" -name '*.cpp')" ]] || fail "sources installed as headers"
pass "layout: command, 13 shared libraries, headers, CMake package, pkg-config, plugin"

# Nothing installed points back into the build tree: RUNPATHs are relative to the file.
for f in "$P/bin/appear" "$P"/lib/libappear_*.so.*.*.* "$P/lib/appear/oiio-plugins/cmf.imageio.so"; do
  rp=$(readelf -d "$f" | sed -n 's/.*R\(UN\)\{0,1\}PATH.*\[\(.*\)\]/\2/p')
  [[ "$rp" == '$ORIGIN'* ]] || fail "$(basename "$f") has RUNPATH '$rp', not relative to \$ORIGIN"
done
grep -rqF "$APPEAR_BUILD" "$P/lib/cmake" "$P/lib/pkgconfig" && fail "the package files name the build folder"
unresolved=$(env -u LD_LIBRARY_PATH ldd "$P/bin/appear" | grep -E "appear|not found" | grep -vF "$P/" || true)
[[ -z "$unresolved" ]] || fail "the installed command resolves libraries outside the prefix: $unresolved"
run 0 env -u LD_LIBRARY_PATH "$P/bin/appear" manifold build "$lemon" --class lemon --keep 1 --dim 1 -o "$T/lemon.cmf"
pass "the installed command runs and links only the prefix's libraries"

# A CMake consumer against the prefix only (no package registry, no build tree).
cp -r "$APPEAR_SOURCE/tests/install/consumer" "$T/consumer"
cmake -S "$T/consumer" -B "$T/consumer-build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$P" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$T/cfg.log" 2>&1 \
  || fail "configuring the consumer: $(tail -20 "$T/cfg.log")"
cmake --build "$T/consumer-build" >"$T/build.log" 2>&1 || fail "building the consumer: $(tail -30 "$T/build.log")"
consumer="$T/consumer-build/balance_and_look"
env -u LD_LIBRARY_PATH ldd "$consumer" | grep -F libappear_oiio | grep -qF "$P/lib/" \
  || fail "the consumer does not link the installed libappear_oiio: $(ldd "$consumer" | grep appear)"

# Its pixels are the command's: the same filter and transform, through the installed headers.
oiiotool "$lemon" --resize 160x160 --pattern constant:color=0.55,0.5,0.42,1 160x160 4 --over \
  --ch R,G,B --colorconvert sRGB linear -d float -o "$T/shot.exr"
run 0 env -u LD_LIBRARY_PATH "$consumer" "$T/lemon.cmf" "$T/shot.exr" "$T/balanced.exr" "$T/graded.exr" 0.7
consumer_method=$(sed -n 's/^illuminant .* by //p' "$T/out")
run 0 "$P/bin/appear" wb "$T/shot.exr" --class "$T/lemon.cmf=none" --type float -o "$T/cli-balanced.exr" --json
[[ -n "$consumer_method" && $(json_get "$T/out" "['images'][0]['method']") == "$consumer_method" ]] ||
  fail "the consumer's method ($consumer_method) is not the command's: $(cat "$T/out")"
run 0 "$P/bin/appear" ocio apply "$T/lemon.cmf" "$T/cli-balanced.exr" --strength 0.7 --type float -o "$T/cli-graded.exr"
idiff -fail 1e-6 "$T/balanced.exr" "$T/cli-balanced.exr" >"$T/idiff.txt" || fail "the consumer's white balance differs from appear wb: $(cat "$T/idiff.txt")"
idiff -fail 1e-6 "$T/graded.exr" "$T/cli-graded.exr" >"$T/idiff.txt" || fail "the consumer's look differs from appear ocio apply: $(cat "$T/idiff.txt")"
idiff -fail 0.01 "$T/graded.exr" "$T/balanced.exr" >/dev/null 2>&1 && fail "the look changed nothing: the comparison proves nothing"
pass "find_package(appear COMPONENTS oiio ocio): a consumer built against the prefix gives appear's pixels"

# An unknown component is refused by name.
mkdir -p "$T/bad"
printf 'cmake_minimum_required(VERSION 3.25)\nproject(b CXX)\nfind_package(appear REQUIRED COMPONENTS oiio renderer)\n' >"$T/bad/CMakeLists.txt"
cmake -S "$T/bad" -B "$T/bad-build" -DCMAKE_PREFIX_PATH="$P" >"$T/bad.log" 2>&1 && fail "an unknown component was accepted"
grep -q "appear has no component 'renderer'" "$T/bad.log" || fail "unknown component message: $(cat "$T/bad.log")"
pass "find_package refuses an unknown component by name"

# pkg-config alone.
export PKG_CONFIG_PATH="$P/lib/pkgconfig"
pkg-config --exists appear-oiio appear-ocio || fail "pkg-config cannot resolve appear-oiio / appear-ocio"
# As make runs it: the shell re-reads pkg-config's words, so its escaped spaces hold.
eval "c++ -O1 \"$APPEAR_SOURCE/tests/install/pkgconfig_consumer.cpp\" -o \"$T/pc\" $(pkg-config --cflags --libs appear) -Wl,-rpath,\"$P/lib\"" \
  2>"$T/pc.log" || fail "building with pkg-config: $(cat "$T/pc.log")"
run 0 "$T/pc" "$T/lemon.cmf"
stdout_has "class lemon, 1D"
stdout_has "dE00 2.0425"
pass "pkg-config --cflags --libs appear builds and links a program"

# Stock oiiotool reads a .cmf through the installed plugin folder, found by sourcing the
# installed environment snippet.
out=$(env -u OIIO_LIBRARY_PATH sh -c '. "$1/share/appear/appear-env.sh" && . "$1/share/appear/appear-env.sh" && echo "$OIIO_LIBRARY_PATH" && oiiotool "$2" -o "$3"' \
  sh "$P" "$T/lemon.cmf" "$T/strip.png") || fail "oiiotool with the installed plugin: $out"
[[ "$out" == "$P/lib/appear/oiio-plugins" ]] || fail "appear-env.sh sourced twice gives OIIO_LIBRARY_PATH='$out'"
iinfo "$T/strip.png" | grep -q "128 x    1" || fail "the strip is not 128 x 1: $(iinfo "$T/strip.png")"
pass "oiiotool reads a .cmf through the installed plugin (appear-env.sh sets OIIO_LIBRARY_PATH once)"
