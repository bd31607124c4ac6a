// The compiled serial-vector loops against the library's own (app/serial_vector_ops.h): every
// operation CVODE may call, on the same data, with every special case of the coefficients and
// every aliasing of the arguments, must leave the same bits. The weighted RMS norm is ours on
// purpose (four partial sums): it must equal the library's to rounding.
#include "app/serial_vector_ops.h"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace b747::app {
namespace {

class SerialVectorOps : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &context_), 0);
    n_ = GetParam();
    for (auto& v : library_) v = N_VNew_Serial(n_, context_);
    for (auto& v : compiled_) {
      v = N_VNew_Serial(n_, context_);
      install_compiled_vector_ops(v);
    }
    std::mt19937_64 rng(20261223);
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-6, 6), pick(0, 9);
    for (auto& values : data_) {
      values.resize(static_cast<std::size_t>(n_));
      for (double& x : values) {
        const int k = pick(rng);  // exact zeros, unit and constraint-like values, and spread
        x = k == 0 ? 0.0 : k == 1 ? 1.0 : k == 2 ? -0.5 : k == 3 ? 2.0 : mantissa(rng) * std::ldexp(1.0, exponent(rng));
      }
    }
  }
  void TearDown() override {
    for (auto& v : library_) N_VDestroy(v);
    for (auto& v : compiled_) N_VDestroy(v);
    SUNContext_Free(&context_);
  }

  // Both sets of vectors hold the same data again.
  void load() {
    for (std::size_t k = 0; k < kVectors; ++k) {
      std::memcpy(N_VGetArrayPointer(library_[k]), data_[k].data(), sizeof(double) * data_[k].size());
      std::memcpy(N_VGetArrayPointer(compiled_[k]), data_[k].data(), sizeof(double) * data_[k].size());
    }
  }
  void expect_same_bits(const char* what) {
    for (std::size_t k = 0; k < kVectors; ++k)
      EXPECT_EQ(std::memcmp(N_VGetArrayPointer(library_[k]), N_VGetArrayPointer(compiled_[k]),
                            sizeof(double) * static_cast<std::size_t>(n_)),
                0)
          << what << ", vector " << k;
  }
  static bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

  static constexpr std::size_t kVectors = 4;
  SUNContext context_ = nullptr;
  int n_ = 0;
  std::array<N_Vector, kVectors> library_{}, compiled_{};
  std::array<std::vector<double>, kVectors> data_;
};

TEST_P(SerialVectorOps, LinearSumLeavesTheLibrarysBitsForEveryCaseAndAliasing) {
  const std::array<double, 7> coefficients = {1.0, -1.0, 0.0, 0.3, -0.3, 2.5, 1.0 / 3.0};
  // (x, y, z) as indices into the four vectors: distinct, z = x, z = y, x = y
  const std::array<std::array<int, 3>, 4> aliasings = {{{0, 1, 2}, {0, 1, 0}, {0, 1, 1}, {0, 0, 2}}};
  for (double a : coefficients)
    for (double b : coefficients)
      for (const auto& [x, y, z] : aliasings) {
        load();
        library_[0]->ops->nvlinearsum(a, library_[x], b, library_[y], library_[z]);
        compiled_[0]->ops->nvlinearsum(a, compiled_[x], b, compiled_[y], compiled_[z]);
        expect_same_bits(("linear sum a = " + std::to_string(a) + ", b = " + std::to_string(b) + ", aliasing " +
                          std::to_string(x) + std::to_string(y) + std::to_string(z))
                             .c_str());
      }
}

TEST_P(SerialVectorOps, ElementwiseOperationsLeaveTheLibrarysBits) {
  N_Vector_Ops lib = library_[0]->ops, ours = compiled_[0]->ops;
  const auto& L = library_;
  const auto& C = compiled_;
  for (double c : {1.0, -1.0, 0.0, 0.7, -2.5}) {
    load();
    lib->nvscale(c, L[0], L[1]);
    ours->nvscale(c, C[0], C[1]);
    lib->nvscale(c, L[2], L[2]);
    ours->nvscale(c, C[2], C[2]);
    expect_same_bits("scale");
    load();
    lib->nvconst(c, L[1]);
    ours->nvconst(c, C[1]);
    lib->nvaddconst(L[0], c, L[2]);
    ours->nvaddconst(C[0], c, C[2]);
    lib->nvcompare(std::fabs(c), L[0], L[3]);
    ours->nvcompare(std::fabs(c), C[0], C[3]);
    expect_same_bits("const, add const, compare");
  }
  load();
  lib->nvprod(L[0], L[1], L[2]);
  ours->nvprod(C[0], C[1], C[2]);
  lib->nvdiv(L[1], L[3], L[3]);
  ours->nvdiv(C[1], C[3], C[3]);
  expect_same_bits("product, quotient");
  load();
  lib->nvabs(L[0], L[1]);
  ours->nvabs(C[0], C[1]);
  lib->nvinv(L[2], L[3]);
  ours->nvinv(C[2], C[3]);
  expect_same_bits("abs, inverse");
  load();
  EXPECT_EQ(lib->nvinvtest(L[0], L[1]), ours->nvinvtest(C[0], C[1]));
  EXPECT_EQ(lib->nvconstrmask(L[2], L[0], L[3]), ours->nvconstrmask(C[2], C[0], C[3]));
  expect_same_bits("inverse test, constraint mask");
}

TEST_P(SerialVectorOps, ReductionsLeaveTheLibrarysBits) {
  load();
  N_Vector_Ops lib = library_[0]->ops, ours = compiled_[0]->ops;
  const auto& L = library_;
  const auto& C = compiled_;
  EXPECT_TRUE(same_bits(lib->nvdotprod(L[0], L[1]), ours->nvdotprod(C[0], C[1])));
  EXPECT_TRUE(same_bits(lib->nvdotprodlocal(L[0], L[1]), ours->nvdotprodlocal(C[0], C[1])));
  EXPECT_TRUE(same_bits(lib->nvmaxnorm(L[0]), ours->nvmaxnorm(C[0])));
  EXPECT_TRUE(same_bits(lib->nvmin(L[1]), ours->nvmin(C[1])));
  EXPECT_TRUE(same_bits(lib->nvwl2norm(L[0], L[1]), ours->nvwl2norm(C[0], C[1])));
  EXPECT_TRUE(same_bits(lib->nvl1norm(L[2]), ours->nvl1norm(C[2])));
  EXPECT_TRUE(same_bits(lib->nvminquotient(L[0], L[1]), ours->nvminquotient(C[0], C[1])));
  EXPECT_TRUE(same_bits(lib->nvwrmsnormmask(L[0], L[1], L[2]), ours->nvwrmsnormmask(C[0], C[1], C[2])));
  EXPECT_TRUE(same_bits(lib->nvwsqrsummasklocal(L[0], L[1], L[2]), ours->nvwsqrsummasklocal(C[0], C[1], C[2])));
  // ours by design: the same terms summed in four chains
  const double norm = lib->nvwrmsnorm(L[0], L[1]);
  EXPECT_NEAR(ours->nvwrmsnorm(C[0], C[1]), norm, 1e-15 * norm);
  const double sum = lib->nvwsqrsumlocal(L[0], L[1]);
  EXPECT_NEAR(ours->nvwsqrsumlocal(C[0], C[1]), sum, 1e-15 * sum);
  expect_same_bits("reductions change nothing");
}

// 43: the plant's state; 7: the remainder of the four-way norm; 1: a single element
INSTANTIATE_TEST_SUITE_P(Lengths, SerialVectorOps, ::testing::Values(43, 7, 1));

}  // namespace
}  // namespace b747::app
