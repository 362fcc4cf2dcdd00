#include "sim/detail/small_inverse.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace glab {
namespace {

// Column-major storage, leading dimension 6, as LAPACK receives the matrix. Indices are 0-based; each loop below is
// the reference routine's loop, in its order (floating-point results depend on it).
constexpr int kLd = 6;
double& at(double* a, int i, int j) { return a[i + kLd * j]; }

thread_local std::uint64_t calls = 0;

// dlaswp: row interchanges k1..k2-1 of ipiv applied to N columns.
template <int N>
void laswp(double* a, int k1, int k2, const int* ipiv) {
  for (int i = k1; i < k2; ++i)
    if (ipiv[i] != i)
      for (int j = 0; j < N; ++j) std::swap(at(a, i, j), at(a, ipiv[i], j));
}

// dgetrf2: recursive LU of the M x N block at a (M >= N), partial pivoting; returns LAPACK's info (0: regular).
// The recursion's sizes are template arguments, so each level compiles to fixed loops.
template <int M, int N>
int getrf2(double* a, int* ipiv) {
  if constexpr (M == 1) {
    ipiv[0] = 0;
    return a[0] == 0 ? 1 : 0;
  } else if constexpr (N == 1) {
    int p = 0;  // idamax: the first of the largest magnitudes
    double largest = std::abs(a[0]);
    for (int i = 1; i < M; ++i)
      if (std::abs(a[i]) > largest) {
        p = i;
        largest = std::abs(a[i]);
      }
    ipiv[0] = p;
    if (a[p] == 0) return 1;
    if (p != 0) std::swap(a[0], a[p]);
    if (std::abs(a[0]) >= std::numeric_limits<double>::min()) {
      const double r = 1.0 / a[0];  // dscal by the reciprocal
      for (int i = 1; i < M; ++i) a[i] = r * a[i];
    } else {
      for (int i = 1; i < M; ++i) a[i] = a[i] / a[0];
    }
    return 0;
  } else {
    constexpr int kMin = M < N ? M : N, n1 = kMin / 2, n2 = N - n1;
    int info = getrf2<M, n1>(a, ipiv);
    double* a12 = a + kLd * n1;
    double* a21 = a + n1;
    double* a22 = a12 + n1;
    laswp<n2>(a12, 0, n1, ipiv);
    // dtrsm (left, lower, no transpose, unit diagonal): A12 = inv(L11) A12.
    for (int j = 0; j < n2; ++j)
      for (int k = 0; k < n1; ++k)
        if (at(a12, k, j) != 0)
          for (int i = k + 1; i < n1; ++i) at(a12, i, j) = at(a12, i, j) - at(a12, k, j) * at(a, i, k);
    // dgemm (alpha -1, beta 1): A22 = A22 - A21 A12.
    for (int j = 0; j < n2; ++j)
      for (int l = 0; l < n1; ++l) {
        const double temp = -at(a12, l, j);
        for (int i = 0; i < M - n1; ++i) at(a22, i, j) = at(a22, i, j) + temp * at(a21, i, l);
      }
    const int info2 = getrf2<M - n1, n2>(a22, ipiv + n1);
    if (info == 0 && info2 > 0) info = info2 + n1;
    for (int i = n1; i < kMin; ++i) ipiv[i] += n1;
    laswp<n1>(a, n1, kMin, ipiv);
    return info;
  }
}

// dgetri after dgetrf: dtrtri (dtrti2, upper, non-unit), then the unblocked solve for inv(A) and the column swaps.
void getri(double* a, const int* ipiv) {
  for (int j = 0; j < kLd; ++j) {
    at(a, j, j) = 1.0 / at(a, j, j);
    const double ajj = -at(a, j, j);
    // dtrmv (upper, no transpose, non-unit) of the leading j x j block on column j's top, then dscal by ajj.
    double* x = a + kLd * j;
    for (int c = 0; c < j; ++c)
      if (x[c] != 0) {
        const double temp = x[c];
        for (int i = 0; i < c; ++i) x[i] = x[i] + temp * at(a, i, c);
        x[c] = x[c] * at(a, c, c);
      }
    for (int i = 0; i < j; ++i) x[i] = ajj * x[i];
  }
  double work[kLd];
  for (int j = kLd - 1; j >= 0; --j) {
    for (int i = j + 1; i < kLd; ++i) {
      work[i] = at(a, i, j);
      at(a, i, j) = 0;
    }
    // dgemv (no transpose, alpha -1, beta 1): column j -= A(:, j+1:) work(j+1:).
    for (int c = j + 1; c < kLd; ++c) {
      const double temp = -work[c];
      for (int i = 0; i < kLd; ++i) at(a, i, j) = at(a, i, j) + temp * at(a, i, c);
    }
  }
  for (int j = kLd - 2; j >= 0; --j)
    if (ipiv[j] != j)
      for (int i = 0; i < kLd; ++i) std::swap(at(a, i, j), at(a, i, ipiv[j]));
}

}  // namespace

std::uint64_t small_inverse_calls() { return calls; }

}  // namespace glab

namespace SimTK {
template <>
Mat<6, 6, double, 6, 1>::TInvert lapackInverse<6, double, 6, 1>(const Mat<6, 6, double, 6, 1>& m) {
  ++glab::calls;
  Mat<6, 6, double, 6, 1>::TInvert inv = m;  // dense, column-major: what LAPACK is given
  double* a = &inv(0, 0);
  int ipiv[6];
  const int info = glab::getrf2<6, 6>(a, ipiv);
  SimTK_ERRCHK1_ALWAYS(info == 0, "lapackInverse(Mat<>)",
                       "Matrix is singular so can't be inverted (Lapack getrf info=%d).", info);
  glab::getri(a, ipiv);
  return inv;
}
}  // namespace SimTK
