#include "spc_kernels.h"

#include <algorithm>
#include <cstring>

namespace b747::control::detail {

namespace {

typedef double Lanes2 __attribute__((vector_size(2 * sizeof(double))));
typedef double Lanes4 __attribute__((vector_size(4 * sizeof(double))));

// Four lanes in two SSE2 registers.
struct QuadSse2 {
  Lanes2 lo, hi;
  void zero() { lo = hi = Lanes2{}; }
  void load(const double* p) {
    std::memcpy(&lo, p, sizeof lo);
    std::memcpy(&hi, p + 2, sizeof hi);
  }
  void add_product(const QuadSse2& a, double b) {
    lo += a.lo * b;
    hi += a.hi * b;
  }
  void add_product(const QuadSse2& a, const QuadSse2& b) {
    lo += a.lo * b.lo;
    hi += a.hi * b.hi;
  }
  void add(const QuadSse2& a) {
    lo += a.lo;
    hi += a.hi;
  }
  double lane(int i) const { return i < 2 ? lo[i] : hi[i - 2]; }
  double sum() const { return (lo[0] + lo[1]) + (hi[0] + hi[1]); }
};

// Four lanes in one AVX2 register (only used inside the target("avx2") functions).
struct QuadAvx2 {
  Lanes4 v;
  void zero() { v = Lanes4{}; }
  void load(const double* p) { std::memcpy(&v, p, sizeof v); }
  void add_product(const QuadAvx2& a, double b) { v += a.v * b; }
  void add_product(const QuadAvx2& a, const QuadAvx2& b) { v += a.v * b.v; }
  void add(const QuadAvx2& a) { v += a.v; }
  double lane(int i) const { return v[i]; }
  double sum() const { return (v[0] + v[1]) + (v[2] + v[3]); }
};

// A tile of Quads·4 rows × Cols columns. The accumulators are locals that never escape, so they
// stay in registers; each c(i, j) is one chain of products and sums in k whatever the tile's
// shape, so the tiling does not change any result. AVX2 takes two quads a tile: 8 independent
// accumulators hide the latency of the additions, which 4 do not (SSE2 would need 16 registers
// for them and spill).
template <class Quad, int Quads, int Cols>
[[gnu::always_inline]] inline void tile(const double* a, Eigen::Index a_stride, const double* b, Eigen::Index b_stride,
                                        Eigen::Index depth, Eigen::Ref<Eigen::MatrixXd> out, bool accumulate) {
  Quad c[Quads][Cols];
  for (auto& row : c)
    for (auto& c_qj : row) c_qj.zero();
  for (Eigen::Index k = 0; k < depth; ++k) {
    Quad a_k[Quads];
    for (int q = 0; q < Quads; ++q) a_k[q].load(a + k * a_stride + q * kTileRows);
    for (int j = 0; j < Cols; ++j) {
      const double b_kj = b[k + j * b_stride];
      for (int q = 0; q < Quads; ++q) c[q][j].add_product(a_k[q], b_kj);
    }
  }
  for (int j = 0; j < out.cols(); ++j)
    for (int i = 0; i < out.rows(); ++i) {
      const double c_ij = c[i / kTileRows][j].lane(i % kTileRows);
      if (accumulate)
        out(i, j) += c_ij;
      else
        out(i, j) = c_ij;
    }
}

template <class Quad, int Quads>
[[gnu::always_inline]] inline void tile_row(const double* a, Eigen::Index a_stride, const double* b,
                                            Eigen::Index b_stride, Eigen::Index depth,
                                            Eigen::Ref<Eigen::MatrixXd> out, bool accumulate) {
  const Eigen::Index cols = out.cols();
  for (Eigen::Index c = 0; c < cols; c += kTileCols) {
    auto block = out.middleCols(c, std::min<Eigen::Index>(kTileCols, cols - c));
    const double* b_c = b + c * b_stride;
    switch (block.cols()) {
      case 1: tile<Quad, Quads, 1>(a, a_stride, b_c, b_stride, depth, block, accumulate); break;
      case 2: tile<Quad, Quads, 2>(a, a_stride, b_c, b_stride, depth, block, accumulate); break;
      case 3: tile<Quad, Quads, 3>(a, a_stride, b_c, b_stride, depth, block, accumulate); break;
      default: tile<Quad, Quads, 4>(a, a_stride, b_c, b_stride, depth, block, accumulate); break;
    }
  }
}

template <class Quad, int MaxQuads>
[[gnu::always_inline]] inline void panel_product_impl(const double* a, Eigen::Index a_stride, const double* b,
                                                      Eigen::Index b_stride, Eigen::Index depth,
                                                      Eigen::Ref<Eigen::MatrixXd> out, bool accumulate) {
  const Eigen::Index rows = out.rows();
  for (Eigen::Index r = 0; r < rows;) {
    const Eigen::Index left = rows - r;
    if (MaxQuads >= 2 && left > kTileRows) {
      const Eigen::Index n = std::min<Eigen::Index>(2 * kTileRows, left);
      tile_row<Quad, 2>(a + r, a_stride, b, b_stride, depth, out.middleRows(r, n), accumulate);
      r += n;
    } else {
      const Eigen::Index n = std::min<Eigen::Index>(kTileRows, left);
      tile_row<Quad, 1>(a + r, a_stride, b, b_stride, depth, out.middleRows(r, n), accumulate);
      r += n;
    }
  }
}

// Partial sums of a matrix-vector product per row: k mod kPhases. One chain per row would wait
// on each addition's latency; kPhases·Quads independent chains keep the adder busy.
constexpr int kPhases = 4;

// Quads·4 rows of out (+)= a·x; each row's sum is (s₀ + s₁) + (s₂ + s₃) with s_j the sum over
// k ≡ j (mod 4) in order of k, whatever Quads is.
template <class Quad, int Quads>
[[gnu::always_inline]] inline void matvec_rows(const double* a, Eigen::Index a_stride, const double* x,
                                               Eigen::Index depth, double* out, int rows, bool accumulate) {
  Quad s[kPhases][Quads];
  for (auto& phase : s)
    for (auto& s_q : phase) s_q.zero();
  Eigen::Index k = 0;
  for (; k + kPhases <= depth; k += kPhases)
    for (int j = 0; j < kPhases; ++j)
      for (int q = 0; q < Quads; ++q) {
        Quad a_k;
        a_k.load(a + (k + j) * a_stride + q * kTileRows);
        s[j][q].add_product(a_k, x[k + j]);
      }
  for (int j = 0; k < depth; ++k, ++j)
    for (int q = 0; q < Quads; ++q) {
      Quad a_k;
      a_k.load(a + k * a_stride + q * kTileRows);
      s[j][q].add_product(a_k, x[k]);
    }
  for (int q = 0; q < Quads; ++q) {
    s[0][q].add(s[1][q]);
    s[2][q].add(s[3][q]);
    s[0][q].add(s[2][q]);
    for (int i = 0; i < kTileRows && q * kTileRows + i < rows; ++i) {
      double& o = out[q * kTileRows + i];
      o = accumulate ? o + s[0][q].lane(i) : s[0][q].lane(i);
    }
  }
}

template <class Quad, int MaxQuads>
[[gnu::always_inline]] inline void matvec_impl(const double* a, Eigen::Index a_stride, const double* x,
                                               Eigen::Index depth, double* out, int rows, bool accumulate) {
  for (int r = 0; r < rows;) {
    const int left = rows - r;
    if (MaxQuads >= 2 && left > kTileRows) {
      matvec_rows<Quad, 2>(a + r, a_stride, x, depth, out + r, std::min(2 * kTileRows, left), accumulate);
      r += 2 * kTileRows;
    } else {
      matvec_rows<Quad, 1>(a + r, a_stride, x, depth, out + r, std::min(kTileRows, left), accumulate);
      r += kTileRows;
    }
  }
}

// A plain loop: each row is independent, so the vectoriser widens it to the target's registers
// without changing any result.
[[gnu::always_inline]] inline void rotate_pair_impl(double* u, double* v, Eigen::Index count, double c, double s,
                                                    double scale) {
  const double cu = c * scale, su = s * scale;
  for (Eigen::Index i = 0; i < count; ++i) {
    const double ui = u[i], vi = v[i];
    u[i] = cu * ui + s * vi;
    v[i] = c * vi - su * ui;
  }
}

// Rows of x solved together in the back substitution.
constexpr int kPanel = 4;

// By panels of kPanel rows, from the bottom: the sums of a panel over the rows already solved
// are a tiled product with kPanel·Rhs independent 4-lane accumulators (row by row, the solve is
// one serial chain of dot products); the panel itself is then solved directly.
template <class Quad, int Rhs>
[[gnu::always_inline]] inline void solve_impl(const double* L, Eigen::Index ls, double* x, Eigen::Index xs, int n) {
  constexpr int kLanes = 4;
  int end = n;  // rows [end, n) are solved
  int width = n % kPanel == 0 ? kPanel : n % kPanel;  // only the bottom panel may be narrower
  while (end > 0) {
    const int begin = end - width;
    Quad acc[kPanel][Rhs];
    for (auto& row : acc)
      for (auto& a : row) a.zero();
    int j = end;
    if (width == kPanel) {  // the bottom panel has no solved rows below it
      for (; j + kLanes <= n; j += kLanes) {
        Quad xj[Rhs];
        for (int c = 0; c < Rhs; ++c) xj[c].load(x + c * xs + j);
        for (int i = 0; i < kPanel; ++i) {
          Quad l_ji;
          l_ji.load(L + (begin + i) * ls + j);
          for (int c = 0; c < Rhs; ++c) acc[i][c].add_product(l_ji, xj[c]);
        }
      }
    }
    for (int i = width - 1; i >= 0; --i) {
      const double* l_i = L + (begin + i) * ls;
      for (int c = 0; c < Rhs; ++c) {
        double* x_c = x + c * xs;
        double sum = acc[i][c].sum();
        for (int k = j; k < n; ++k) sum += l_i[k] * x_c[k];
        for (int k = begin + i + 1; k < end; ++k) sum += l_i[k] * x_c[k];
        x_c[begin + i] = (x_c[begin + i] - sum) / l_i[begin + i];
      }
    }
    end = begin;
    width = kPanel;
  }
}

void panel_product_sse2(const double* a, Eigen::Index as, const double* b, Eigen::Index bs, Eigen::Index depth,
                        Eigen::Ref<Eigen::MatrixXd> out, bool accumulate) {
  panel_product_impl<QuadSse2, 1>(a, as, b, bs, depth, out, accumulate);
}
__attribute__((target("avx2"))) void panel_product_avx2(const double* a, Eigen::Index as, const double* b,
                                                        Eigen::Index bs, Eigen::Index depth,
                                                        Eigen::Ref<Eigen::MatrixXd> out, bool accumulate) {
  panel_product_impl<QuadAvx2, 2>(a, as, b, bs, depth, out, accumulate);
}

void matvec_sse2(const double* a, Eigen::Index as, const double* x, Eigen::Index depth, double* out, int rows,
                 bool accumulate) {
  matvec_impl<QuadSse2, 1>(a, as, x, depth, out, rows, accumulate);
}
__attribute__((target("avx2"))) void matvec_avx2(const double* a, Eigen::Index as, const double* x,
                                                 Eigen::Index depth, double* out, int rows, bool accumulate) {
  matvec_impl<QuadAvx2, 2>(a, as, x, depth, out, rows, accumulate);
}

void rotate_pair_sse2(double* u, double* v, Eigen::Index count, double c, double s, double scale) {
  rotate_pair_impl(u, v, count, c, s, scale);
}
__attribute__((target("avx2"))) void rotate_pair_avx2(double* u, double* v, Eigen::Index count, double c, double s,
                                                      double scale) {
  rotate_pair_impl(u, v, count, c, s, scale);
}

void solve_sse2(const double* L, Eigen::Index ls, double* x, Eigen::Index xs, int n, int rhs) {
  if (rhs == 2)
    solve_impl<QuadSse2, 2>(L, ls, x, xs, n);
  else
    solve_impl<QuadSse2, 1>(L, ls, x, xs, n);
}
__attribute__((target("avx2"))) void solve_avx2(const double* L, Eigen::Index ls, double* x, Eigen::Index xs, int n,
                                                int rhs) {
  if (rhs == 2)
    solve_impl<QuadAvx2, 2>(L, ls, x, xs, n);
  else
    solve_impl<QuadAvx2, 1>(L, ls, x, xs, n);
}

}  // namespace

// -DB747_SPC_SSE2_KERNELS pins the SSE2 build (to time it, or to compare results with AVX2's).
bool wide_kernels() {
#ifdef B747_SPC_SSE2_KERNELS
  return false;
#else
  static const bool wide = __builtin_cpu_supports("avx2");
  return wide;
#endif
}

void panel_product(const double* a, Eigen::Index a_stride, const double* b, Eigen::Index b_stride,
                   Eigen::Index depth, Eigen::Ref<Eigen::MatrixXd> out, bool accumulate) {
  (wide_kernels() ? panel_product_avx2 : panel_product_sse2)(a, a_stride, b, b_stride, depth, out, accumulate);
}

void matvec(const double* a, Eigen::Index a_stride, const double* x, Eigen::Index depth, double* out, int rows,
            bool accumulate) {
  (wide_kernels() ? matvec_avx2 : matvec_sse2)(a, a_stride, x, depth, out, rows, accumulate);
}

void rotate_pair(double* u, double* v, Eigen::Index count, double c, double s, double scale) {
  (wide_kernels() ? rotate_pair_avx2 : rotate_pair_sse2)(u, v, count, c, s, scale);
}

void solve_lower_transposed(const double* L, Eigen::Index ls, double* x, Eigen::Index xs, int n, int rhs) {
  (wide_kernels() ? solve_avx2 : solve_sse2)(L, ls, x, xs, n, rhs);
}

}  // namespace b747::control::detail
