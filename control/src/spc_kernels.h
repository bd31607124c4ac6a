// The SPC's hot kernels: the register-tiled small product of the Markov recursion and the
// structured GᵀQG, the matrix-vector product of the free response, the Givens rotation of a
// column pair, and the panelled back substitution of the gains. Eigen's GEMM would pack both operands on every call, which at these sizes (a few
// rows and columns, depth ≤ a few hundred) costs about as much as the product.
//
// Each kernel is built twice, for SSE2 (the x86-64 baseline) and for AVX2 without FMA, and the
// one the CPU supports is picked at run time. The two do the same products and sums in the same
// order lane by lane (4-lane accumulators: two SSE2 registers or one AVX2 register), so the
// results are bit-identical on every machine; AVX2 only does twice as much per instruction.
#pragma once

#include <Eigen/Core>

namespace b747::control::detail {

// Rows of a product tile and its most columns. The a panel of a product must hold kTileRows
// rows (pad the matrix's rows to a multiple of it).
constexpr int kTileRows = 4;
constexpr int kTileCols = 4;

constexpr int padded_rows(int rows) { return (rows + kTileRows - 1) / kTileRows * kTileRows; }

// out (any size) = a·b, or out += a·b: a is padded_rows(out.rows()) × depth with column stride
// a_stride, b is depth × out.cols() with column stride b_stride.
void panel_product(const double* a, Eigen::Index a_stride, const double* b, Eigen::Index b_stride,
                   Eigen::Index depth, Eigen::Ref<Eigen::MatrixXd> out, bool accumulate);

// out[0, rows) = a·x, or += a·x: a is padded_rows(rows) × depth with column stride a_stride.
void matvec(const double* a, Eigen::Index a_stride, const double* x, Eigen::Index depth, double* out, int rows,
            bool accumulate);

// Column pair (u, v) ← (u, v)·[c·scale −s·scale; s c]ᵀ over `count` rows, i.e. the rotation
// applied to [scale·u, v], with the scale folded into the coefficients: one pass, 4 products a row.
void rotate_pair(double* u, double* v, Eigen::Index count, double c, double s, double scale);

// x ← L⁻ᵀ x for rhs ∈ {1, 2} columns of x (column stride xs), L the n × n lower-triangular matrix
// at `L` (column stride ls).
void solve_lower_transposed(const double* L, Eigen::Index ls, double* x, Eigen::Index xs, int n, int rhs);

// Whether every entry is finite: 0·x is 0 for a finite x and NaN otherwise, so one vectorised
// sum checks the whole matrix (Eigen's allFinite tests entry by entry).
inline bool all_finite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return (m.array() * 0.0).sum() == 0.0; }

// Which build of the kernels runs here (true: AVX2).
bool wide_kernels();

}  // namespace b747::control::detail
