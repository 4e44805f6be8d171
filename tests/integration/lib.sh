# Shared helpers for the integration test scripts (sourced, not run).
set -euo pipefail
: "${APPEAR:?APPEAR must point at the built appear binary}"
T=$(mktemp -d)
# The look-node cache of ocio apply --quality table stays inside the test.
export APPEAR_CACHE_DIR="$T/cache"
trap 'chmod -R u+w "$T" 2>/dev/null || true; umount "$T/full" 2>/dev/null || true; rm -rf "$T" || true' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }
pass() { echo "ok: $*"; }

# The path of a fetched sample file by name, or skip the test.
need_sample() {
  local f=""
  [[ -d "${APPEAR_SAMPLES:-}" ]] && f=$(find "$APPEAR_SAMPLES" -name "$1" -type f | head -1)
  [[ -n "$f" ]] || skip "sample $1 not fetched (run scripts/fetch-samples)"
  echo "$f"
}

# run CODE CMD...: runs CMD, keeps stdout/stderr in $T/out and $T/err, checks the exit code.
run() {
  local want=$1; shift
  set +e
  "$@" >"$T/out" 2>"$T/err"
  local got=$?
  set -e
  [[ $got == "$want" ]] || fail "'$*' exited $got, expected $want; stderr: $(cat "$T/err")"
}

# stderr_has TEXT: the last run's stderr contains TEXT.
stderr_has() { grep -qF -- "$1" "$T/err" || fail "stderr lacks '$1': $(cat "$T/err")"; }
stdout_has() { grep -qF -- "$1" "$T/out" || fail "stdout lacks '$1': $(cat "$T/out")"; }

# no_temporaries DIR: no half-written temporary files were left behind.
no_temporaries() {
  local left
  left=$(find "$1" -name '.*.tmp-*' 2>/dev/null | head -3)
  [[ -z "$left" ]] || fail "temporary files left in $1: $left"
}

json_get() { /usr/bin/python3 -c "import json,sys; d=json.load(open('$1')); print(eval('d' + sys.argv[1]))" "$2"; }
