#!/usr/bin/env bash
# Sanitizer builds (GCC 12):
#   build-asan/  ASan + UBSan (-fno-sanitize-recover: any report fails the test) of the whole
#                project; runs the whole ctest suite.
#   build-tsan/  TSan of the concurrent paths (TBB arenas in remesh, gRPC server threads, the job
#                store's workers, the coordinator's task fan-out to worker processes); runs the
#                service, reliability and distributed tests and the pipeline's multi-thread tests
#                (thread-count determinism, the CLI with --threads 2).
#                Tests scale their own time budgets by the sanitizer's slowdown
#                (tests/test_util.h, kSanitizerSlowdown).
# Every process a test starts (dcquad-server coordinator/worker children, whose stderr some tests
# silence, and the dcquad CLI) is instrumented too: each sanitizer writes its reports to
# build-*/sanitizer-reports/ (log_path), and a run with any report there fails, printing them.
# Usage: scripts/sanitize.sh [asan|tsan|all] (default all). Extra ctest arguments: CTEST_ARGS.
# Expensive: each is a full build (~15-25 min on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
jobs=${SANITIZE_JOBS:-$(nproc 2>/dev/null || echo 2)}  # SANITIZE_JOBS: build parallelism
supp="$PWD/scripts/sanitizers"
# run_ctest REPORT_DIR CTEST_ARGS...: ctest, then fail if any process left a sanitizer report.
run_ctest() {
  local reports=$1 rc=0 f
  shift
  ctest "$@" || rc=$?
  for f in "$reports"/*; do
    [ -e "$f" ] || continue
    echo "=== sanitizer report $f" && cat "$f"
    rc=1
  done
  return $rc
}
common=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
        -DDCQUAD_WERROR=OFF -DDCQUAD_BUILD_BENCH=OFF -DDCQUAD_BUILD_TESTS=ON)

if [ "$what" = asan ] || [ "$what" = all ]; then
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S . -B build-asan "${common[@]}" "-DCMAKE_CXX_FLAGS=$flags" \
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
  cmake --build build-asan -j "$jobs"
  reports="$PWD/build-asan/sanitizer-reports" && rm -rf "$reports" && mkdir -p "$reports"
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:log_path=$reports/asan" \
  LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan" \
    run_ctest "$reports" --test-dir build-asan --output-on-failure -j "$jobs" --timeout 1800 ${CTEST_ARGS:-}
fi

if [ "$what" = tsan ] || [ "$what" = all ]; then
  flags="-fsanitize=thread -fno-omit-frame-pointer"
  # TBB's join, invisible to TSan in Debian's uninstrumented libtbb, made visible by a wrapper of
  # r1::execute_and_wait (scripts/sanitizers/tbb_tsan_sync.cpp says why and what it adds).
  mkdir -p build-tsan
  ${CXX:-c++} -std=c++17 $flags -O1 -g1 -c "$supp/tbb_tsan_sync.cpp" -o build-tsan/tbb_tsan_sync.o
  rm -f build-tsan/libtbb_tsan_sync.a && ar rcs build-tsan/libtbb_tsan_sync.a build-tsan/tbb_tsan_sync.o
  wrap="-Wl,--wrap=_ZN3tbb6detail2r116execute_and_waitERNS0_2d14taskERNS2_18task_group_contextERNS2_12wait_contextES6_"
  cmake -S . -B build-tsan "${common[@]}" "-DCMAKE_CXX_FLAGS=$flags" \
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread $wrap" \
    "-DCMAKE_CXX_STANDARD_LIBRARIES=$PWD/build-tsan/libtbb_tsan_sync.a -ltbb" >/dev/null
  cmake --build build-tsan -j "$jobs" --target dcquad_service_test dcquad_reliability_test dcquad_pipeline_test \
    dcquad_distributed_test dcquad-server dcquad
  # The pipeline's TBB paths: its thread-count determinism test and the CLI on 2 threads (the RealMesh
  # suite runs the same arenas on 15 meshes, hours under TSan).
  tsan_tests="dcquad_(service|reliability|distributed)_test\."
  tsan_tests+="|dcquad_pipeline_test\.(Pipeline\.OutputDoesNotDependOnThreadCount|Cli\.RemeshWritesMeshAndReport)"
  # Not under TSan: the 67 MB single-stream upload (no concurrency in it; ASan and the normal build run
  # it): TSan-instrumented protobuf copies made it exceed even its scaled 600 s call deadline (946 s).
  # Nor the distributed TLS test: its coordinator child gets a report with no dcquad frame on either
  # access (libgrpc hands a channel-args string built on the main thread to its event_engine thread;
  # the read is libstdc++'s uninstrumented string copy, the write's stack is lost), which no
  # suppression can name without also hiding std::string races in our code. The same fan-out runs
  # without TLS in the other Cluster tests.
  tsan_skip="LargeUploadOf1_4MVerticesArrivesInChunks|WorkersBehindTlsAndATokenServeACoordinator"
  reports="$PWD/build-tsan/sanitizer-reports" && rm -rf "$reports" && mkdir -p "$reports"
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp:log_path=$reports/tsan" \
    run_ctest "$reports" --test-dir build-tsan --output-on-failure -j 1 --timeout 1800 -R "$tsan_tests" -E "$tsan_skip" \
    ${CTEST_ARGS:-}
fi
