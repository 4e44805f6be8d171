# The .deb tier (opt-in: scripts/test --deb): CPack's appear and appear-dev packages installed
# with apt into a throwaway Debian 12 made by debootstrap, then used there as a new user would:
# the command on a sample, stock oiiotool reading a .cmf in a login shell (/etc/profile.d sets
# the plugin folder), the consumer project built against /usr, and a clean removal. Needs root
# and the Debian archive; takes several minutes.
source "$(dirname "$0")/lib.sh"
: "${APPEAR_BUILD:?APPEAR_BUILD must name the build folder}"
[[ $(id -u) == 0 ]] || skip "needs root (debootstrap and chroot)"
command -v debootstrap >/dev/null || skip "debootstrap is not installed (scripts/deps installs it)"
lemon=$(need_sample lemon.png)
R="$T/root"
# /proc is mounted inside the chroot: unmount it before anything is deleted, and never let the
# removal cross into a mounted file system.
trap 'umount "$R/proc" 2>/dev/null || true; rm -rf --one-file-system "$T" || true' EXIT

cpack -G DEB -B "$T/packages" --config "$APPEAR_BUILD/CPackConfig.cmake" >"$T/cpack.log" 2>&1 \
  || fail "cpack: $(tail -20 "$T/cpack.log")"
debs=("$T"/packages/appear_*.deb "$T"/packages/appear-dev_*.deb)
[[ -f "${debs[0]}" && -f "${debs[1]}" ]] || fail "cpack made $(ls "$T/packages")"
pass "cpack -G DEB: $(basename "${debs[0]}"), $(basename "${debs[1]}")"

mirror=$(sed -n 's/^URIs: *//p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -1)
debootstrap --variant=minbase bookworm "$R" "${mirror:-http://deb.debian.org/debian}" >"$T/debootstrap.log" 2>&1 \
  || skip "debootstrap could not make a Debian 12 (no archive?): $(tail -3 "$T/debootstrap.log")"
mount -t proc proc "$R/proc" || skip "cannot mount /proc in the chroot"
in_root() { chroot "$R" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root DEBIAN_FRONTEND=noninteractive "$@"; }

mkdir -p "$R/tmp/appear"
cp "${debs[@]}" "$lemon" "$R/tmp/appear/"
cp -r "$APPEAR_SOURCE/tests/install/consumer" "$R/tmp/appear/consumer"
in_root apt-get update -qq >"$T/apt.log" 2>&1 || fail "apt-get update in the chroot: $(tail -5 "$T/apt.log")"
in_root apt-get install -y -qq --no-install-recommends /tmp/appear/"$(basename "${debs[0]}")" \
  /tmp/appear/"$(basename "${debs[1]}")" openimageio-tools cmake g++ make >>"$T/apt.log" 2>&1 \
  || fail "apt-get install of the packages: $(tail -20 "$T/apt.log")"
pass "apt-get installs both packages and their dependencies into a fresh Debian 12"

in_root appear --version >"$T/version" || fail "appear --version in the chroot"
in_root appear manifold build /tmp/appear/lemon.png --class lemon --keep 1 --dim 1 -o /tmp/appear/lemon.cmf \
  >"$T/build.out" 2>&1 || fail "appear manifold build in the chroot: $(cat "$T/build.out")"
in_root sh -lc 'oiiotool /tmp/appear/lemon.cmf -o /tmp/appear/strip.png && iinfo /tmp/appear/strip.png' >"$T/oiio.out" 2>&1 \
  || fail "oiiotool in a login shell of the chroot: $(cat "$T/oiio.out")"
grep -q "128 x    1" "$T/oiio.out" || fail "the strip: $(cat "$T/oiio.out")"
pass "the installed command runs, and a login shell's oiiotool reads .cmf files"

in_root sh -c 'cd /tmp/appear && cmake -S consumer -B consumer-build -DCMAKE_BUILD_TYPE=Release && cmake --build consumer-build' \
  >"$T/consumer.log" 2>&1 || fail "the consumer against /usr: $(tail -30 "$T/consumer.log")"
oiiotool "$lemon" --resize 160x160 --pattern constant:color=0.55,0.5,0.42,1 160x160 4 --over \
  --ch R,G,B --colorconvert sRGB linear -d float -o "$R/tmp/appear/shot.exr"
in_root /tmp/appear/consumer-build/balance_and_look /tmp/appear/lemon.cmf /tmp/appear/shot.exr \
  /tmp/appear/balanced.exr /tmp/appear/graded.exr 0.7 >"$T/run.out" 2>&1 || fail "the consumer: $(cat "$T/run.out")"
grep -q "by on-manifold" "$T/run.out" || fail "the consumer: $(cat "$T/run.out")"
pass "the consumer project builds against the installed appear-dev and runs"

in_root apt-get remove -y -qq appear-dev appear >"$T/remove.log" 2>&1 || fail "removing: $(tail -5 "$T/remove.log")"
left=$(in_root sh -c 'ls /usr/bin/appear /usr/lib/libappear_* /usr/lib/appear /usr/include/appear /etc/profile.d/appear.sh 2>/dev/null' || true)
[[ -z "$left" ]] || fail "removal left: $left"
pass "apt-get remove leaves nothing behind"
