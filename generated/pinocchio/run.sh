#!/bin/sh
# PUMA 560 inverse dynamics in one process: symdyn's generated code and generic
# Luh recursion, Pinocchio's RNEA and a hand-written C++ recursion (puma560.cpp).
#
# Pinocchio 4.1.0 is used header-only, from the C++ headers that PyPI's cmeel
# wheels carry (libpinocchio 4.1.0, cmeel-eigen 3.4.1, cmeel-boost 1.90.0),
# installed into a virtual environment under $SYMDYN_PINOCCHIO_DIR (default
# ${TMPDIR:-/tmp}/symdyn-pinocchio). Needs python3 with venv and pip, g++ and
# cargo; not part of CI.
#
# Usage: generated/pinocchio/run.sh [ROUNDS]
# g++ gets -O3 -DNDEBUG (x86-64 baseline, as rustc's default) and then
# $CXXFLAGS (e.g. CXXFLAGS=-march=native); cargo gets RUSTFLAGS and
# CARGO_TARGET_DIR as usual (a target directory set in a cargo config file is
# not seen: set CARGO_TARGET_DIR instead).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
target=${CARGO_TARGET_DIR:-$root/target}
case $target in /*) ;; *) target=$PWD/$target ;; esac
export CARGO_TARGET_DIR="$target"
work=${SYMDYN_PINOCCHIO_DIR:-${TMPDIR:-/tmp}/symdyn-pinocchio}
mkdir -p "$work"
[ -x "$work/venv/bin/pip" ] || python3 -m venv "$work/venv"
"$work/venv/bin/pip" install --quiet libpinocchio==4.1.0 cmeel-eigen==3.4.1 cmeel-boost==1.90.0
prefix=$("$work/venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix
(cd "$root" && cargo build --quiet --release -p symdyn-generated --example c_abi)
# Pinocchio's CMake package sets these for its users (lib/cmake/pinocchio).
defines="-DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12"
cxxflags="-O3 -DNDEBUG ${CXXFLAGS:-}"
echo "g++ $cxxflags (Pinocchio header-only; about a minute)" >&2
# shellcheck disable=SC2086
g++ -std=c++17 $cxxflags $defines -I"$here" -I"$prefix/include" -I"$prefix/include/eigen3" \
    "$here/puma560.cpp" "$target/release/examples/libc_abi.a" -lpthread -ldl -lm -o "$work/puma560"
"$work/puma560" "$@"
