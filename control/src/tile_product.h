// A register-tiled small matrix product for the SPC's hot loops (the Markov recursion and the
// structured GᵀQG): c = Σ_k a(:, k) b(k, :) over a kTileRows × depth panel of a and a
// depth × ≤kTileCols panel of b. Eigen's GEMM packs both operands on every call, which at these
// sizes (a few rows and columns, depth ≤ a few hundred) costs about as much as the product.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace b747::control::detail {

// Rows of the tile (two SSE2 registers of doubles) and its most columns. The a panel's columns
// must be 16-byte aligned and hold kTileRows rows (pad the matrix's rows to a multiple of it).
constexpr int kTileRows = 4;
constexpr int kTileCols = 4;

constexpr int padded_rows(int rows) { return (rows + kTileRows - 1) / kTileRows * kTileRows; }

// The accumulator is a local that never escapes, so it stays in registers (returned by value,
// it would live in the caller's memory and be stored on every step of k).
template <int Cols, bool Accumulate>
[[gnu::always_inline]] inline void tile_product_into(const double* a, Eigen::Index a_stride, const double* b, Eigen::Index b_stride,
                       Eigen::Index depth, Eigen::Ref<Eigen::MatrixXd> out) {
  using Column = Eigen::Matrix<double, kTileRows, 1>;
  Eigen::Matrix<double, kTileRows, Cols> c = Eigen::Matrix<double, kTileRows, Cols>::Zero();
  for (Eigen::Index k = 0; k < depth; ++k) {
    const Eigen::Map<const Column, Eigen::Aligned16> a_k(a + k * a_stride);
    for (int j = 0; j < Cols; ++j) c.col(j) += a_k * b[k + j * b_stride];
  }
  if constexpr (Accumulate)
    out += c.topRows(out.rows());
  else
    out = c.topRows(out.rows());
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
