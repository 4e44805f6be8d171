# appear ocio with bad input: a message naming the input and the problem, a non-zero exit,
# nothing written (no LUTs, no config, no temporaries), inputs untouched.
source "$(dirname "$0")/lib.sh"
lemon=$(need_sample lemon.png)
cp "$lemon" "$T/lemon.png"
"$APPEAR" manifold build "$T/lemon.png" --class lemon --keep 1 -o "$T/good.cmf" >/dev/null
before=$(sha256sum "$T/good.cmf" | cut -d' ' -f1)
out="$T/out.d" && mkdir "$out"
check_clean() {
  no_temporaries "$out"
  [[ -z "$(ls -A "$out")" ]] || fail "partial output left: $(ls -A "$out")"
  [[ $(sha256sum "$T/good.cmf" | cut -d' ' -f1) == "$before" ]] || fail "input was modified"
}

# Readers: truncated, corrupted, future version, not a manifold at all.
head -c 60 "$T/good.cmf" >"$T/cut.cmf"
run 1 "$APPEAR" ocio bake "$T/cut.cmf" --out-dir "$out"; stderr_has "$T/cut.cmf: truncated"; check_clean
cp "$T/good.cmf" "$T/future.cmf"; printf '\x02' | dd of="$T/future.cmf" bs=1 seek=8 conv=notrunc status=none
run 1 "$APPEAR" ocio bake "$T/future.cmf" --out-dir "$out"; stderr_has "format version 2 is not supported"; check_clean
run 1 "$APPEAR" ocio apply "$T/future.cmf" "$T/lemon.png" --out-dir "$out"; stderr_has "$T/future.cmf"; check_clean
run 1 "$APPEAR" ocio bake "$T/lemon.png" --out-dir "$out"; stderr_has "$T/lemon.png"; check_clean

# Parameters.
run 2 "$APPEAR" ocio bake "$T/good.cmf" --style blur --out-dir "$out"; stderr_has "blur"; check_clean
run 1 "$APPEAR" ocio bake "$T/good.cmf" --strength 1.5 --out-dir "$out"; stderr_has "strength must be in [0, 1]"; check_clean
run 1 "$APPEAR" ocio bake "$T/good.cmf" --strength -0.1 --out-dir "$out"; stderr_has "strength must be in [0, 1]"; check_clean
run 1 "$APPEAR" ocio bake "$T/good.cmf" --size 200 --out-dir "$out"; stderr_has "size must be in [3, 129]"; check_clean
run 1 "$APPEAR" ocio bake "$T/good.cmf" --style shift --shift 3 --out-dir "$out"; stderr_has "shift must be in [-1, 1]"; check_clean
run 1 "$APPEAR" ocio bake "$T/good.cmf" --radius -1 --out-dir "$out"; stderr_has "radius"; check_clean
run 1 "$APPEAR" ocio apply "$T/good.cmf" "$T/lemon.png" --strength 2 --out-dir "$out"; stderr_has "strength"; check_clean

# Outputs: a folder that cannot be made or written; a missing one is made, parents too.
# The verb writes a folder: -o, a file in every other verb, is refused with the spelling.
run 2 "$APPEAR" ocio bake "$T/good.cmf" -o "$out"; stderr_has "--out-dir DIR"; check_clean
run 2 "$APPEAR" ocio config "$T/good.cmf" --base "$T/good.cmf" -o "$out"; stderr_has "--out-dir DIR"
: >"$T/plainfile"
run 1 "$APPEAR" ocio bake "$T/good.cmf" --out-dir "$T/plainfile/looks"
stderr_has "--out-dir $T/plainfile/looks: cannot create the folder"
run 0 "$APPEAR" ocio bake "$T/good.cmf" --out-dir "$T/made/looks"
[[ -f "$T/made/looks/config.ocio" ]] || fail "a missing output folder was not made"
if [[ $(id -u) != 0 ]]; then
  mkdir "$T/ro" && chmod 555 "$T/ro"
  run 1 "$APPEAR" ocio bake "$T/good.cmf" --out-dir "$T/ro"; stderr_has "$T/ro"
  [[ -z "$(ls -A "$T/ro")" ]] || fail "files left in the read-only folder"
fi
# A full disk half way through: nothing of the bake stays (a 64 KB tmpfs, when mounting works).
mkdir "$T/full"
if mount -t tmpfs -o size=64k tmpfs "$T/full" 2>/dev/null; then
  run 1 "$APPEAR" ocio bake "$T/good.cmf" --size 17 --out-dir "$T/full"; stderr_has "$T/full"
  [[ -z "$(ls -A "$T/full")" ]] || fail "partial bake left on a full disk: $(ls -A "$T/full")"
  umount "$T/full"
fi

# A base config that does not validate, or lacks the named space; the base stays untouched.
printf 'ocio_profile_version: 2\nroles:\n  scene_linear: nowhere\ncolorspaces: []\n' >"$T/bad.ocio"
bb=$(sha256sum "$T/bad.ocio")
run 1 "$APPEAR" ocio config "$T/good.cmf" --base "$T/bad.ocio" --out-dir "$out"; stderr_has "$T/bad.ocio"; check_clean
[[ $(sha256sum "$T/bad.ocio") == "$bb" ]] || fail "the base config was modified"
echo "not yaml: [" >"$T/junk.ocio"
run 1 "$APPEAR" ocio config "$T/good.cmf" --base "$T/junk.ocio" --out-dir "$out"; stderr_has "$T/junk.ocio"; check_clean

# apply: a bad image among good ones is reported, the others are done, exit 1; never over an input.
echo "not a png" >"$T/broken.png"
run 1 "$APPEAR" ocio apply "$T/good.cmf" "$T/lemon.png" "$T/broken.png" --out-dir "$out"
stderr_has "$T/broken.png"; stdout_has "1 of 2 images done, 1 failed"
[[ -s "$out/lemon.png" ]] || fail "the good image was not written"
rm -f "$out/lemon.png"
run 1 "$APPEAR" ocio apply "$T/good.cmf" "$T/lemon.png" -o "$T/lemon.png"; stderr_has "input"
[[ $(sha256sum "$T/lemon.png" | cut -d' ' -f1) == $(sha256sum "$lemon" | cut -d' ' -f1) ]] || fail "an input was overwritten"
check_clean
pass "appear ocio rejects bad input cleanly"
