#!/usr/bin/env bash
# Sanitizer builds (GCC 12):
#   build-asan/  ASan + UBSan (-fno-sanitize-recover: any report fails the test) of the whole
#                project; runs the whole ctest suite.
#   build-tsan/  TSan of the concurrent paths (TBB arenas in remesh, gRPC server threads, the job
#                store's workers); runs the service and reliability tests.
# Usage: scripts/sanitize.sh [asan|tsan|all] (default all). Extra ctest arguments: CTEST_ARGS.
# Expensive: each is a full build (~15-25 min on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
jobs=${SANITIZE_JOBS:-$(nproc 2>/dev/null || echo 2)}  # SANITIZE_JOBS: build parallelism
supp="$PWD/scripts/sanitizers"
common=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
        -DDCQUAD_WERROR=OFF -DDCQUAD_BUILD_BENCH=OFF -DDCQUAD_BUILD_TESTS=ON)

if [ "$what" = asan ] || [ "$what" = all ]; then
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S . -B build-asan "${common[@]}" "-DCMAKE_CXX_FLAGS=$flags" \
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
  cmake --build build-asan -j "$jobs"
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1" \
  LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 1800 ${CTEST_ARGS:-}
fi

if [ "$what" = tsan ] || [ "$what" = all ]; then
  flags="-fsanitize=thread -fno-omit-frame-pointer"
  cmake -S . -B build-tsan "${common[@]}" "-DCMAKE_CXX_FLAGS=$flags" \
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread" >/dev/null
  cmake --build build-tsan -j "$jobs" --target dcquad_service_test dcquad_reliability_test dcquad-server
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp" \
    ctest --test-dir build-tsan --output-on-failure -j 1 --timeout 1800 -R "dcquad_(service|reliability)_test" \
    ${CTEST_ARGS:-}
fi
