// A register-tiled small matrix product for the SPC's hot loops (the Markov recursion and the
// structured GᵀQG): c = Σ_k a(:, k) b(k, :) over a kTileRows × depth panel of a and a
// depth × ≤kTileCols panel of b. Eigen's GEMM packs both operands on every call, which at these
// sizes (a few rows and columns, depth ≤ a few hundred) costs about as much as the product.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstring>

namespace b747::control::detail {

// Rows of the tile (two SSE2 registers of doubles) and its most columns. The a panel's columns
// must be 16-byte aligned and hold kTileRows rows (pad the matrix's rows to a multiple of it).
constexpr int kTileRows = 4;
constexpr int kTileCols = 4;

// The hot kernels are built twice, for the default ISA and for AVX2 (without FMA, so the
// products and sums round exactly as in the default build); the loader picks one at start-up.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__) && !defined(B747_SPC_DEFAULT_ISA_ONLY)
#define SPC_WIDE_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define SPC_WIDE_KERNEL
#endif

constexpr int padded_rows(int rows) { return (rows + kTileRows - 1) / kTileRows * kTileRows; }

// A column of the tile as a GCC vector: two SSE2 registers in the default build, one AVX2
// register in a SPC_WIDE_KERNEL's wide clone.
typedef double TileColumn __attribute__((vector_size(kTileRows * sizeof(double))));

// The accumulators are locals that never escape, so they stay in registers (returned by value,
// they would live in the caller's memory and be stored on every step of k). Each c(i, j) is one
// chain of products and sums in k, the same at any vector width, so the result is bit-identical
// whichever clone runs.
template <int Cols, bool Accumulate>
[[gnu::always_inline]] inline void tile_product_into(const double* a, Eigen::Index a_stride, const double* b,
                                                     Eigen::Index b_stride, Eigen::Index depth,
                                                     Eigen::Ref<Eigen::MatrixXd> out) {
  TileColumn c[Cols];
  for (int j = 0; j < Cols; ++j) c[j] = TileColumn{};
  for (Eigen::Index k = 0; k < depth; ++k) {
    TileColumn a_k;
    std::memcpy(&a_k, a + k * a_stride, sizeof a_k);
    for (int j = 0; j < Cols; ++j) c[j] += a_k * b[k + j * b_stride];
  }
  for (int j = 0; j < out.cols(); ++j)
    for (int i = 0; i < out.rows(); ++i) {
      if constexpr (Accumulate)
        out(i, j) += c[j][i];
      else
        out(i, j) = c[j][i];
    }
}

// out (≤ kTileRows × ≤ kTileCols) = (or +=) the top out.rows() rows of a·b; a has column stride
// a_stride, b (depth × out.cols()) column stride b_stride.
template <bool Accumulate = false>
[[gnu::always_inline]] inline void tile_product(const double* a, Eigen::Index a_stride, const double* b, Eigen::Index b_stride,
                  Eigen::Index depth, Eigen::Ref<Eigen::MatrixXd> out) {
  switch (out.cols()) {
    case 1: tile_product_into<1, Accumulate>(a, a_stride, b, b_stride, depth, out); break;
    case 2: tile_product_into<2, Accumulate>(a, a_stride, b, b_stride, depth, out); break;
    case 3: tile_product_into<3, Accumulate>(a, a_stride, b, b_stride, depth, out); break;
    default: tile_product_into<4, Accumulate>(a, a_stride, b, b_stride, depth, out); break;
  }
}

// out (rows × cols, any size) = (or +=) a·b by tiles: a is padded_rows(out.rows()) × depth with
// column stride a_stride, b is depth × out.cols() with column stride b_stride.
template <bool Accumulate = false>
[[gnu::always_inline]] inline void panel_product(const double* a, Eigen::Index a_stride, const double* b, Eigen::Index b_stride,
                   Eigen::Index depth, Eigen::Ref<Eigen::MatrixXd> out) {
  const Eigen::Index rows = out.rows(), cols = out.cols();
  for (Eigen::Index r = 0; r < rows; r += kTileRows)
    for (Eigen::Index c = 0; c < cols; c += kTileCols)
      tile_product<Accumulate>(a + r, a_stride, b + c * b_stride, b_stride, depth,
                               out.block(r, c, std::min<Eigen::Index>(kTileRows, rows - r),
                                         std::min<Eigen::Index>(kTileCols, cols - c)));
}

}  // namespace b747::control::detail
