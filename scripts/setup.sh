#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# scripts/setup.sh: make sure the toolchain and node_modules are in place. Quiet when they are.
#   - system tools (emcc, GLM, Catch2, Chromium, cmake, g++, clang-19 with libFuzzer and the
#     sanitizer runtimes for the fuzz stage): installed with apt when root,
#     otherwise the apt command is printed and the script fails;
#   - node_modules: (re)installed when missing or older than package.json / package-lock.json.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$INBETWEEN_ROOT"

APT_PACKAGES=(emscripten libglm-dev catch2 chromium clang-19 libfuzzer-19-dev libclang-rt-19-dev)
missing=()
command -v emcc >/dev/null 2>&1               || missing+=("emcc (emscripten)")
[ -f /usr/include/glm/glm.hpp ]               || missing+=("/usr/include/glm (libglm-dev)")
[ -f /usr/include/catch2/catch.hpp ] || [ -f /usr/lib/cmake/Catch2/Catch2Config.cmake ] \
                                              || missing+=("Catch2 (catch2)")
[ -x /usr/bin/chromium ]                      || missing+=("/usr/bin/chromium (chromium)")
command -v clang++-19 >/dev/null 2>&1         || missing+=("clang++-19 (clang-19)")
[ -f /usr/lib/llvm-19/lib/libFuzzer.a ]       || missing+=("libFuzzer (libfuzzer-19-dev)")
compgen -G '/usr/lib/llvm-19/lib/clang/*/lib/linux/libclang_rt.asan-*.a' >/dev/null \
                                              || missing+=("clang sanitizer runtimes (libclang-rt-19-dev)")
# cmake and g++ are not pulled in by the packages above; add them only when absent.
extra=()
command -v cmake >/dev/null 2>&1 || { missing+=("cmake"); extra+=(cmake); }
command -v g++   >/dev/null 2>&1 || { missing+=("g++");   extra+=(g++); }

if [ ${#missing[@]} -gt 0 ]; then
  say "setup: missing: ${missing[*]}"
  if [ "$(id -u)" = 0 ]; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update
    apt-get install -y "${APT_PACKAGES[@]}" "${extra[@]}"
  else
    say "Install the toolchain as root, then run this again:"
    say "  sudo apt-get install -y ${APT_PACKAGES[*]}${extra[*]:+ ${extra[*]}}"
    exit 1
  fi
fi

command -v node >/dev/null 2>&1 || die "node is not installed (Node >= 18 is needed)"
command -v npm  >/dev/null 2>&1 || die "npm is not installed"

# node_modules: the stamp is written after a successful install, so an interrupted install
# or a newer package.json / lockfile triggers a fresh one.
stamp=node_modules/.inbetween-setup-stamp
if [ -L node_modules ]; then
  # Shared with another checkout (a git worktree linking the main one's): npm ci here would
  # empty that checkout's node_modules, so it is left alone; only a different lockfile is told.
  shared="$(dirname "$(readlink -f node_modules)")"
  # An if, not an && chain: a chain that stops early would be the script's exit status.
  if [ -f "$shared/package-lock.json" ] && ! cmp -s package-lock.json "$shared/package-lock.json"; then
    say "setup: WARNING node_modules is linked to $shared, whose package-lock.json differs; run npm ci there or unlink"
  fi
elif [ ! -f "$stamp" ] || [ package.json -nt "$stamp" ] || \
   { [ -f package-lock.json ] && [ package-lock.json -nt "$stamp" ]; }; then
  # npm ci is exact and reproducible; fall back to npm install when there is no lockfile or
  # package.json was edited after it (locally; CI always uses npm ci and fails on a stale lock).
  if [ -f package-lock.json ] && { [ -n "${CI:-}" ] || [ ! package.json -nt package-lock.json ]; }; then
    say "setup: npm ci"
    npm ci --no-audit --no-fund --loglevel=error
  else
    say "setup: npm install"
    npm install --no-audit --no-fund --loglevel=error
  fi
  touch "$stamp"
fi
