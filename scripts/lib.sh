# SPDX-License-Identifier: MIT
# shellcheck shell=bash
# scripts/lib.sh: shell helpers shared by setup.sh, start.sh and test.sh (source it).

# Every script works from the repository root, wherever it is called from.
INBETWEEN_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

say()    { printf '%s\n' "$*"; }
warn()   { printf 'WARNING: %s\n' "$*" >&2; }
die()    { printf 'ERROR: %s\n' "$*" >&2; exit 1; }
banner() { printf '\n==== %s ====\n' "$*"; }
