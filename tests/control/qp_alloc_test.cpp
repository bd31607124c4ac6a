// DenseQp::solve() must not touch the heap. Eigen allocates with std::malloc, not operator new,
// so allocations are counted at the malloc level: in a plain build this file interposes
// malloc/calloc/realloc/free and the aligned variants (forwarding to glibc's __libc_* entry
// points, glibc's documented replacement mechanism); under AddressSanitizer, which owns malloc,
// it installs the sanitizer's malloc hook instead. Counting happens only while a counter is
// alive, so the other tests in this executable are unaffected.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <vector>

#include "control/qp.h"
#include "qp_test_problems.h"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void note_allocation() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void*, std::size_t), void (*free_hook)(const volatile void*));

namespace {
void asan_malloc_hook(const volatile void*, std::size_t) { note_allocation(); }
void asan_free_hook(const volatile void*) {}
const int g_hooks_installed =
    __sanitizer_install_malloc_and_free_hooks(asan_malloc_hook, asan_free_hook);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);

void* malloc(std::size_t size) noexcept {
  note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  note_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  note_allocation();
  return __libc_realloc(pointer, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  note_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** pointer, std::size_t alignment, std::size_t size) noexcept {
  note_allocation();
  *pointer = __libc_memalign(alignment, size);
  return *pointer == nullptr ? ENOMEM : 0;
}
void free(void* pointer) noexcept { __libc_free(pointer); }
}
#endif

namespace b747::control {
namespace {

// Counts heap allocations on any thread between construction and count().
class AllocationCounter {
 public:
  AllocationCounter() {
    g_allocations = 0;
    g_counting = true;
  }
  ~AllocationCounter() { g_counting = false; }
  long count() const {
    g_counting = false;
    return g_allocations.load();
  }
};

// Each kind of allocation is counted on its own; the results escape through volatile stores, so
// the compiler cannot elide a malloc/free pair. The hook is live, so a zero below is a real zero.
TEST(QpAlloc, CounterSeesMallocNewAndEigen) {
  void* volatile sink = nullptr;
  {
    AllocationCounter counter;
    sink = std::malloc(64);
    EXPECT_GE(counter.count(), 1) << "malloc";
  }
  std::free(sink);
  {
    AllocationCounter counter;
    auto owned = std::make_unique<double[]>(16);
    sink = owned.get();
    EXPECT_GE(counter.count(), 1) << "operator new";
  }
  {
    AllocationCounter counter;
    Eigen::VectorXd eigen_vector(100);
    sink = eigen_vector.data();
    EXPECT_GE(counter.count(), 1) << "Eigen";
  }
}

TEST(QpAlloc, SolveDoesNotAllocate) {
  using qp_test::Qp;
  for (const int inputs : {4, 7}) {
    qp_test::MpcSequence mpc(inputs, 900u + static_cast<unsigned>(inputs));
    const int n = mpc.num_variables(), m = mpc.num_constraints();
    DenseQp warm(n, m);
    DenseQp cold(n, m, {.warm_start = false});
    DenseQp capped(n, m, {.max_iterations = 1, .warm_start = false});
    // Inputs that end in every status, built before counting.
    qp_test::Random random(31);
    const Qp random_qp = qp_test::random_feasible_qp(random, n, m);
    Qp infeasible = random_qp;
    infeasible.A.row(1) = -infeasible.A.row(0);
    infeasible.b(1) = -infeasible.b(0) - 1.0;
    Qp indefinite = random_qp;
    indefinite.H(0, 0) = -1.0;

    int statuses_seen[4] = {0, 0, 0, 0};
    AllocationCounter counter;
    for (int step = 1; step <= 60; ++step) {
      const Qp& qp = mpc.qp();
      ++statuses_seen[static_cast<int>(warm.solve(qp.H, qp.g, qp.A, qp.b))];
      ++statuses_seen[static_cast<int>(cold.solve(qp.H, qp.g, qp.A, qp.b))];
      ++statuses_seen[static_cast<int>(capped.solve(qp.H, qp.g, qp.A, qp.b))];
      g_counting = false;  // the test harness's own plant step may allocate
      mpc.advance(warm.solution(), step);
      g_counting = true;
    }
    for (const Qp* qp : std::array<const Qp*, 3>{&random_qp, &infeasible, &indefinite}) {
      ++statuses_seen[static_cast<int>(warm.solve(qp->H, qp->g, qp->A, qp->b))];
      ++statuses_seen[static_cast<int>(cold.solve(qp->H, qp->g, qp->A, qp->b))];
    }
    EXPECT_EQ(counter.count(), 0) << "inputs " << inputs;
    for (int status = 0; status < 4; ++status) {
      EXPECT_GT(statuses_seen[status], 0) << to_string(static_cast<QpStatus>(status));
    }
  }
}

}  // namespace
}  // namespace b747::control
