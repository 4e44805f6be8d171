# ocio apply --quality table keeps the table nodes it evaluated between processes (issue 14,
# point 5: repeat runs): a repeat run gives the same pixels as a fresh one, a damaged or foreign
# cache file changes nothing, an unwritable cache folder does not fail the run, --no-cache
# neither reads nor writes, and another strength does not take the first look's nodes.
source "$(dirname "$0")/lib.sh"
apple=$(need_sample apple.jpg)
oiiotool "$apple" --resize 96x72 --colorconvert sRGB linear -d float -o "$T/a.exr"
"$APPEAR" manifold build "$apple" --class fruit --dim 2 --mask none -o "$T/f.cmf" \
  >/dev/null 2>&1 || fail "manifold build failed"
apply() { "$APPEAR" ocio apply "$T/f.cmf" "$T/a.exr" --quality table "$@"; }
same() { idiff -fail 0 -failpercent 0 "$1" "$2" >/dev/null || fail "$3: $1 and $2 differ"; }

run 0 apply --strength 0.7 --no-cache -o "$T/fresh.exr"
[[ ! -e "$APPEAR_CACHE_DIR" ]] || fail "--no-cache wrote $(find "$APPEAR_CACHE_DIR")"
run 0 apply --strength 0.7 -o "$T/first.exr"
cached=$(find "$APPEAR_CACHE_DIR" -name '*.nodes')
[[ $(echo "$cached" | wc -l) == 1 && -s "$cached" ]] || fail "no cache file: $cached"
run 0 apply --strength 0.7 -o "$T/repeat.exr"
same "$T/fresh.exr" "$T/first.exr" "first run"
same "$T/fresh.exr" "$T/repeat.exr" "repeat run from the cache"
pass "a repeat run from the cache gives the fresh run's pixels"

# Another look (a near-equal strength) has its own file and its own values.
run 0 apply --strength 0.7000001 -o "$T/other.exr"
[[ $(find "$APPEAR_CACHE_DIR" -name '*.nodes' | wc -l) == 2 ]] || fail "one file for two looks"
run 0 apply --strength 0.7000001 --no-cache -o "$T/other-fresh.exr"
same "$T/other-fresh.exr" "$T/other.exr" "near-equal look"

# Damage: a flipped byte, a truncated file, another look's file under this name.
cp "$cached" "$T/good.nodes"
printf '\xff' | dd of="$cached" bs=1 seek=200 conv=notrunc status=none
run 0 apply --strength 0.7 -o "$T/damaged.exr"
same "$T/fresh.exr" "$T/damaged.exr" "damaged cache file"
head -c 100 "$T/good.nodes" >"$cached"
run 0 apply --strength 0.7 -o "$T/truncated.exr"
same "$T/fresh.exr" "$T/truncated.exr" "truncated cache file"
other=$(find "$APPEAR_CACHE_DIR" -name '*.nodes' ! -samefile "$cached")
cp "$other" "$cached"
run 0 apply --strength 0.7 -o "$T/foreign.exr"
same "$T/fresh.exr" "$T/foreign.exr" "another look's cache file"
pass "damaged, truncated and foreign cache files change nothing"

# A cache folder that cannot be made (under a regular file) does not fail the run.
touch "$T/plain"
APPEAR_CACHE_DIR="$T/plain/cache" run 0 apply --strength 0.7 -o "$T/nocachedir.exr"
same "$T/fresh.exr" "$T/nocachedir.exr" "unwritable cache folder"
pass "an unwritable cache folder is skipped"
