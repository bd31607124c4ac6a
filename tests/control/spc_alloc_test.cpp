// Spc::step() and Spc::observe() must not touch the heap. Eigen allocates with malloc, so the
// count is taken at the malloc level, and it coexists with qp_alloc_test.cpp, which also hooks
// malloc in this executable:
//  - under AddressSanitizer the sanitizer's malloc hooks are chained (it keeps several), so this
//    file installs its own;
//  - otherwise this file defines glibc's __libc_malloc/calloc/realloc (which the other file's
//    malloc forwards to) plus *weak* malloc/calloc/realloc for when no other file replaces
//    malloc; all of them count and allocate with glibc's __libc_memalign (freed by glibc's free). Counting is scoped to
//    AllocationCounter, and the first test proves the hook sees malloc, new and Eigen, so a
//    zero in the second test is a real zero.
#include <gtest/gtest.h>

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <vector>

#include "control/spc.h"
#include "spc_test_plants.h"

namespace {

std::atomic<bool> g_spc_counting{false};
std::atomic<long> g_spc_allocations{0};

void note_spc_allocation() {
  if (g_spc_counting.load(std::memory_order_relaxed)) g_spc_allocations.fetch_add(1);
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void*, std::size_t), void (*free_hook)(const volatile void*));

namespace {
void spc_malloc_hook(const volatile void*, std::size_t) { note_spc_allocation(); }
void spc_free_hook(const volatile void*) {}
const int g_spc_hooks_installed = __sanitizer_install_malloc_and_free_hooks(spc_malloc_hook, spc_free_hook);
}  // namespace
#else
#if !defined(__GLIBC__)
#error "spc_alloc_test.cpp: the malloc counter is written for glibc"
#endif
extern "C" {
// glibc entry points this file does not replace; memalign serves every allocation below.
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);
}

namespace {
void* allocate(std::size_t size) { return __libc_memalign(alignof(std::max_align_t), size); }
void* allocate_zeroed(std::size_t count, std::size_t size) {
  std::size_t bytes = 0;
  if (__builtin_mul_overflow(count, size, &bytes)) {
    errno = ENOMEM;
    return nullptr;
  }
  void* pointer = allocate(bytes);
  if (pointer != nullptr) std::memset(pointer, 0, bytes);
  return pointer;
}
void* reallocate(void* pointer, std::size_t size) {
  if (pointer == nullptr) return allocate(size);
  if (size == 0) {
    __libc_free(pointer);
    return nullptr;
  }
  void* moved = allocate(size);
  if (moved == nullptr) return nullptr;
  std::memcpy(moved, pointer, std::min(size, malloc_usable_size(pointer)));
  __libc_free(pointer);
  return moved;
}
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size) {
  note_spc_allocation();
  return allocate(size);
}
void* __libc_calloc(std::size_t count, std::size_t size) {
  note_spc_allocation();
  return allocate_zeroed(count, size);
}
void* __libc_realloc(void* pointer, std::size_t size) {
  note_spc_allocation();
  return reallocate(pointer, size);
}
__attribute__((weak)) void* malloc(std::size_t size) noexcept {
  note_spc_allocation();
  return allocate(size);
}
__attribute__((weak)) void* calloc(std::size_t count, std::size_t size) noexcept {
  note_spc_allocation();
  return allocate_zeroed(count, size);
}
__attribute__((weak)) void* realloc(void* pointer, std::size_t size) noexcept {
  note_spc_allocation();
  return reallocate(pointer, size);
}
}
#endif

namespace b747::control {
namespace {

class AllocationCounter {
 public:
  AllocationCounter() {
    g_spc_allocations = 0;
    g_spc_counting = true;
  }
  ~AllocationCounter() { g_spc_counting = false; }
  long count() const {
    g_spc_counting = false;
    return g_spc_allocations.load();
  }
};

TEST(SpcAlloc, CounterSeesMallocNewAndEigen) {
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

// The production sizes (m = 4 and 7, l = 7, p = 20, N_c = 5, N_p = 50) with every guard on,
// soft output bounds, held and previewed references, a limit change (relaxation), observe().
TEST(SpcAlloc, StepDoesNotAllocate) {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  for (const int m : {4, 7}) {
    const int l = 7;
    test::Normal normal(40u + static_cast<unsigned>(m));
    test::InnovationPlant plant = test::stable_plant(10, m, l, 0.9, 0.99, normal);
    plant.noise_std = 0.05;
    SpcParams params;
    params.past_horizon = 20;
    params.prediction_horizon = 50;
    params.control_horizon = 5;
    params.forgetting = 0.999;
    params.prior_floor = 0.1;
    params.ridge = 1e-6;
    params.output_weight = {1, 10, 0, 0.5, 0, 4, 0};
    params.input_weight.assign(m, 1e-3);
    params.input_rate_weight.assign(m, 1.0);
    SpcOperatingPoint op{std::vector<double>(m, 0.0), std::vector<double>(m, 1.0), std::vector<double>(l, 0.0),
                         std::vector<double>(l, 1.0)};
    Spc spc(m, l, params, op);
    const int samples = 1100;
    MatrixXd U = normal.matrix(m, samples), Y(l, samples);
    for (int k = 0; k < samples; ++k) {
      const VectorXd e = plant.noise_std * normal.vector(l);
      Y.col(k) = plant.output(e);
      plant.advance(U.col(k), e);
    }
    spc.initialise(U, Y);
    const VectorXd wide = VectorXd::Constant(m, 2.0), narrow = VectorXd::Constant(m, 0.1);
    const VectorXd rate = VectorXd::Constant(m, 0.2);
    const VectorXd minus_narrow = -narrow, minus_rate = -rate;  // no temporaries while counting
    VectorXd y_max = VectorXd::Constant(l, INFINITY);
    y_max(1) = 0.5;
    spc.set_output_limits(-y_max, y_max);
    spc.set_input_limits(-wide, wide, -rate, rate);
    VectorXd r = VectorXd::Zero(l), e(l), y(l);
    MatrixXd r_future = MatrixXd::Zero(l, 50);
    const VectorXd u_observed = VectorXd::Zero(m);

    AllocationCounter counter;
    for (int k = 0; k < 120; ++k) {
      g_spc_counting = false;  // the plant simulation below is test harness
      e = plant.noise_std * normal.vector(l);
      y = plant.output(e);
      r(0) = (k / 30) % 2 ? 1.0 : -1.0;
      r_future.row(1).setConstant(0.3 * r(0));
      g_spc_counting = true;
      if (k == 60) spc.set_input_limits(minus_narrow, narrow, minus_rate, rate);  // a fault shrinks the box
      const VectorXd& u = k % 3 == 0 ? spc.step_preview(y, r_future) : spc.step(y, r);
      g_spc_counting = false;
      plant.advance(u, e);
      g_spc_counting = true;
    }
    spc.observe(y, u_observed);
    EXPECT_EQ(counter.count(), 0) << "m = " << m;
    EXPECT_GT(spc.health().relaxed_limits, 0);
    EXPECT_GT(spc.health().updates, 100);
  }
}

}  // namespace
}  // namespace b747::control
