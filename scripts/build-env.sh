#!/usr/bin/env bash
#! Build environment shared by the scripts (sourced, not run): ccache for HiGHS's C++ sources.
# cargo compiles highs-sys (HiGHS, from C++ source through cmake) separately for `cargo clippy` and
# `cargo test` (different build-script hashes); with ccache the second build reuses the objects of the
# first (about 10 minutes less on 2 cores). Only set when ccache is installed and the user has not
# chosen a launcher already. CCACHE_BASEDIR makes the paths inside target/ relative, so the objects of
# one hashed build directory serve the other.
if command -v ccache >/dev/null 2>&1; then
  export CMAKE_C_COMPILER_LAUNCHER="${CMAKE_C_COMPILER_LAUNCHER:-ccache}"
  export CMAKE_CXX_COMPILER_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}"
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(pwd)}"
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
fi
