# What the command-line tests share (sourced): the binary and a scratch folder, the counts, and
# the checks of an exit code and its one line. Usage: source cli_lib.sh path/to/shadelab
set -u
bin="$(realpath "$1")"
root="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect_error NAME FRAGMENT ARGS...: exit code 2, exactly one line on stderr containing FRAGMENT.
expect_error() {
  local name="$1" fragment="$2"
  shift 2
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$? lines
  lines=$(wc -l <"$tmp/err")
  if [ "$rc" -ne 2 ]; then bad "$name: exit code $rc, expected 2 ($(cat "$tmp/err"))"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$name: $lines lines on stderr, expected 1:"; cat "$tmp/err"; return; fi
  if ! grep -qF -- "$fragment" "$tmp/err"; then bad "$name: stderr lacks '$fragment': $(cat "$tmp/err")"; return; fi
  ok
}

expect_success() {
  local name="$1"
  shift
  if "$bin" "$@" >"$tmp/out" 2>"$tmp/err"; then ok; else bad "$name: exit $? ($(cat "$tmp/err"))"; fi
}

is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }
