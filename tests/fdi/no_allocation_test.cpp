// The 10 Hz step must not allocate: count global operator new calls around it.
// The replacement pairs malloc with free, which GCC cannot see through once inlined.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "classifier_scenarios.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace b747::fdi {
namespace {

TEST(Classifier, StepDoesNotAllocate) {
  {  // the counter sees allocations at all
    const long before = g_allocations.load();
    std::vector<double> probe(3);
    EXPECT_GT(g_allocations.load() - before, 0);
  }
  const NominalModel plant = testing::test_plant();
  Classifier classifier(testing::test_model_set(plant), testing::test_classifier_params());
  testing::PlantSimulator simulator(plant, 9);
  testing::StepExcitation excitation(5, 10);
  // Inputs prepared outside the counted region; the step itself is measured.
  std::vector<Eigen::VectorXd> u, y;
  for (int k = 0; k < 300; ++k) {
    u.push_back(excitation.next());
    Eigen::VectorXd effective = u.back();
    if (k > 150) effective[0] = 0.3;  // a lock, so that every branch of the decision runs
    y.push_back(simulator.step(effective));
  }
  const long before = g_allocations.load();
  for (std::size_t k = 0; k < u.size(); ++k) classifier.step(0.1 * static_cast<double>(k), y[k], u[k]);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_FALSE(classifier.mode().nominal());
}

}  // namespace
}  // namespace b747::fdi
