// ThreadSanitizer build only (scripts/sanitize.sh links it with -Wl,--wrap): tells TSan about the
// join of a TBB parallel algorithm, which Debian's uninstrumented libtbb performs out of its sight.
//
// A tbb::parallel_for returns once every task has decremented the root wait_context's reference
// count. The decrements are inlined from TBB's headers into our instrumented code (TSan records
// them as release operations on the counter), but the thread that waits polls the counter inside
// libtbb.so, so TSan never sees the matching acquire, and every result written by a worker and read
// after the loop (e.g. remesh()'s per-submesh BVHs, then read by smoothing) is reported as a race.
// This wrapper of r1::execute_and_wait (the out-of-line entry that tbb::parallel_for and friends
// call) performs that acquire on the same counter after the real call returns, which is exactly
// the happens-before edge TBB guarantees. It adds no other synchronisation: a race between two
// tasks, or between a task and code that does not wait for it, is still reported.
//
// Not part of any CMake target; not built in normal builds.

#include <cstdint>

#include <oneapi/tbb/detail/_task.h>

extern "C" void __tsan_acquire(void* addr);

namespace {

using tbb::detail::d1::task;
using tbb::detail::d1::task_group_context;
using tbb::detail::d1::wait_context;

// wait_context holds {std::uint64_t version_and_traits; std::atomic<std::uint64_t> ref_count;}
// (oneTBB 2021, detail/_task.h); the counter is its second word.
static_assert(sizeof(wait_context) == 2 * sizeof(std::uint64_t), "oneTBB wait_context layout changed");
void* ref_count_address(wait_context& w) { return reinterpret_cast<char*>(&w) + sizeof(std::uint64_t); }

}  // namespace

// The real entry point and our wrapper, by their linker names (see -Wl,--wrap in sanitize.sh).
#define DCQUAD_TBB_EXECUTE_AND_WAIT \
  "_ZN3tbb6detail2r116execute_and_waitERNS0_2d14taskERNS2_18task_group_contextERNS2_12wait_contextES6_"
void real_execute_and_wait(task&, task_group_context&, wait_context&, task_group_context&) __asm__(
    "__real_" DCQUAD_TBB_EXECUTE_AND_WAIT);
void wrap_execute_and_wait(task&, task_group_context&, wait_context&, task_group_context&) __asm__(
    "__wrap_" DCQUAD_TBB_EXECUTE_AND_WAIT);

void wrap_execute_and_wait(task& t, task_group_context& t_ctx, wait_context& w, task_group_context& w_ctx) {
  real_execute_and_wait(t, t_ctx, w, w_ctx);
  __tsan_acquire(ref_count_address(w));
}
