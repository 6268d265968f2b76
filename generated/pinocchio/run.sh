#!/bin/sh
# The PUMA 560 in one process: symdyn's generated forward kinematics, Jacobian,
# tip velocity, Jdot qdot, inverse dynamics (without and with a tool wrench)
# and mass matrix, and its generic Luh recursion; the C that Pinocchio's CasADi
# code generation writes for the same computations (casadi_gen.cpp), compiled
# by gcc at two sets of flags;
# Pinocchio's numeric algorithms; and a hand-written C++ recursion
# (puma560.cpp). Prints the machine and the versions, the operation counts of
# CasADi's functions beside symdyn's, then the agreement checks and the timing
# tables twice: symdyn built as rustc builds by default (x86-64 baseline), and
# symdyn built for this CPU (RUSTFLAGS="-C target-cpu=native", in a target
# directory of its own, $CARGO_TARGET_DIR/native-cpu).
#
# Pinocchio 4.1.0 is used header-only, from the C++ headers that PyPI's cmeel
# wheels carry (libpinocchio 4.1.0, cmeel-eigen 3.4.1, cmeel-boost 1.90.0;
# libpinocchio ships pinocchio/autodiff/casadi.hpp), and CasADi 3.8.2 from its
# PyPI wheel (casadi 3.8.2: CasADi's C++ headers and libcasadi.so, which only
# the generator links). Python only fetches them: they are installed into a
# virtual environment under $SYMDYN_PINOCCHIO_DIR (default
# ${TMPDIR:-/tmp}/symdyn-pinocchio), where the generated C and the programs go
# too. Needs python3 with venv and pip, g++, gcc and cargo; not part of CI.
#
# Usage: generated/pinocchio/run.sh [ROUNDS]
# CasADi's C is compiled twice, with gcc $CASADI_BASE_FLAGS and with
# $CASADI_NATIVE_FLAGS (see below). The C++ program (Pinocchio's numeric
# algorithms, the hand-written recursion) gets g++ -O3 -DNDEBUG (x86-64
# baseline, as rustc's default) and then $CXXFLAGS; cargo gets RUSTFLAGS and
# CARGO_TARGET_DIR as usual (a target directory set in a cargo config file is
# not seen: set CARGO_TARGET_DIR instead). Single jobs throughout.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
target=${CARGO_TARGET_DIR:-$root/target}
case $target in /*) ;; *) target=$PWD/$target ;; esac
export CARGO_TARGET_DIR="$target"
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-1}"
work=${SYMDYN_PINOCCHIO_DIR:-${TMPDIR:-/tmp}/symdyn-pinocchio}
mkdir -p "$work/casadi"
[ -x "$work/venv/bin/pip" ] || python3 -m venv "$work/venv"
"$work/venv/bin/pip" install --quiet libpinocchio==4.1.0 cmeel-eigen==3.4.1 cmeel-boost==1.90.0 casadi==3.8.2
site=$("$work/venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
prefix=$site/cmeel.prefix
casadi=$site/casadi
CASADI_BASE_FLAGS="-O3 -DNDEBUG"
CASADI_NATIVE_FLAGS="-O3 -DNDEBUG -march=native"
cxxflags="-O3 -DNDEBUG ${CXXFLAGS:-}"
rustflags=${RUSTFLAGS:-}

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), CPU family $(lscpu | sed -n 's/^CPU family: *//p') model $(lscpu | sed -n 's/^Model: *//p'), $(nproc) cores; of avx2 fma avx512f it has: $(grep -m 1 -o -w -E 'avx2|fma|avx512f' /proc/cpuinfo | sort -u | tr '\n' ' ')"
echo "gcc: $(gcc --version | head -n 1); g++: $(g++ --version | head -n 1)"
echo "rustc: $(rustc --version)"
echo "Python packages: $("$work/venv/bin/pip" list --format=freeze 2>/dev/null |
    grep -E '^(libpinocchio|casadi|cmeel-eigen|cmeel-boost)==' | tr '\n' ' ')"
echo "commit: $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet HEAD -- . 2>/dev/null || echo ' (with changes)')"

echo "cargo build (symdyn, baseline; RUSTFLAGS='$rustflags')" >&2
(cd "$root" && cargo build --quiet --release -p symdyn --bin symdyn &&
    cargo build --quiet --release -p symdyn-generated --example c_abi)
echo "cargo build (symdyn for this CPU; RUSTFLAGS='$rustflags -C target-cpu=native', $target/native-cpu)" >&2
(cd "$root" && RUSTFLAGS="$rustflags -C target-cpu=native" CARGO_TARGET_DIR="$target/native-cpu" \
    cargo build --quiet --release -p symdyn-generated --example c_abi)

# symdyn's count of inverse_dynamics without wrench: mul/add/neg/trig from the
# puma560 row of `symdyn table` (folded columns).
id_counts=$(cd "$root" && "$target/release/symdyn" table 2>/dev/null | awk -F'|' '
    /^## / { puma = ($0 ~ /^## puma560 /) }
    puma && $2 ~ /`inverse_dynamics without wrench`/ { gsub(/ /, ""); print $3 "/" $4 "/" $5 "/" $6; exit }')
[ -n "$id_counts" ] || { echo "no puma560 'inverse_dynamics without wrench' row in symdyn table" >&2; exit 1; }

# Pinocchio's CMake package sets these for its users (lib/cmake/pinocchio).
defines="-DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12"
includes="-I$here -I$prefix/include -I$prefix/include/eigen3"
echo "g++ casadi_gen.cpp (Pinocchio on casadi::SX; a few minutes)" >&2
# shellcheck disable=SC2086
g++ -std=c++17 -O1 $defines $includes -I"$casadi/include" "$here/casadi_gen.cpp" "$target/release/examples/libc_abi.a" \
    -L"$casadi" -lcasadi -Wl,-rpath,"$casadi" -lpthread -ldl -lm -o "$work/casadi_gen"
rm -f "$work"/casadi/*.c "$work"/casadi/*.h "$work"/casadi/*.o
echo
"$work/casadi_gen" "$work/casadi" "$id_counts" base native
echo
echo "symdyn table: inverse_dynamics without wrench (puma560, folded) = $id_counts (mul/add/neg/trig)"
for p in base base_cse; do
    # shellcheck disable=SC2086
    gcc $CASADI_BASE_FLAGS -c "$work/casadi/${p}_puma560.c" -o "$work/casadi/${p}_puma560.o"
done
for p in native native_cse; do
    # shellcheck disable=SC2086
    gcc $CASADI_NATIVE_FLAGS -c "$work/casadi/${p}_puma560.c" -o "$work/casadi/${p}_puma560.o"
done
echo "g++ $cxxflags puma560.cpp (Pinocchio numeric; about two minutes)" >&2
# shellcheck disable=SC2086
g++ -std=c++17 $cxxflags $defines $includes -I"$work/casadi" \
    -DPUMA560_CASADI_BASE_FLAGS="\"$CASADI_BASE_FLAGS\"" -DPUMA560_CASADI_NATIVE_FLAGS="\"$CASADI_NATIVE_FLAGS\"" \
    -c "$here/puma560.cpp" -o "$work/puma560.o"
objects="$work/puma560.o $work/casadi/base_puma560.o $work/casadi/base_cse_puma560.o $work/casadi/native_puma560.o $work/casadi/native_cse_puma560.o"
# shellcheck disable=SC2086
g++ $objects "$target/release/examples/libc_abi.a" -lpthread -ldl -lm -o "$work/puma560"
# shellcheck disable=SC2086
g++ $objects "$target/native-cpu/release/examples/libc_abi.a" -lpthread -ldl -lm -o "$work/puma560-native"

echo
echo "## symdyn built by rustc's defaults (RUSTFLAGS='$rustflags'); C++ g++ $cxxflags"
echo
"$work/puma560" "$@"
echo
echo "## symdyn built for this CPU (RUSTFLAGS='$rustflags -C target-cpu=native'); C++ g++ $cxxflags"
echo
"$work/puma560-native" "$@"
