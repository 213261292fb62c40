# shellcheck shell=bash
# scripts/lib.sh: shell helpers shared by setup.sh, start.sh and test.sh (source it).

# Every script works from the repository root, wherever it is called from.
INBETWEEN_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

say()    { printf '%s\n' "$*"; }
warn()   { printf 'WARNING: %s\n' "$*" >&2; }
die()    { printf 'ERROR: %s\n' "$*" >&2; exit 1; }
banner() { printf '\n==== %s ====\n' "$*"; }

# Debian's emcc runs its JS optimizer with the machine's Node, which only finds Debian's
# acorn through NODE_PATH (DESIGN.md section 3).
export NODE_PATH="/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}"

# True when dist/inbetween.mjs exists and nothing the WASM build reads is newer.
wasm_is_fresh() {
  local out="$INBETWEEN_ROOT/dist/inbetween.mjs"
  [ -f "$out" ] || return 1
  local newer
  newer="$(cd "$INBETWEEN_ROOT" && find core/include core/src wasm/bindings scripts/build-wasm.sh \
             -type f -newer "$out" -print -quit 2>/dev/null)"
  [ -z "$newer" ]
}
