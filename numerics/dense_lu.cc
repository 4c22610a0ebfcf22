#include "numerics/dense_lu.h"

#include <cmath>
#include <utility>

namespace awdsim {

int DenseLuFactor(double* a, int n, int* pivots) {
  for (int i = 0; i < n * n; ++i) {
    if (!std::isfinite(a[i])) return -1;
  }
  for (int k = 0; k < n; ++k) {
    double* col_k = a + static_cast<long>(k) * n;
    int p = k;
    double largest = std::abs(col_k[k]);
    for (int i = k + 1; i < n; ++i) {
      const double v = std::abs(col_k[i]);
      if (v > largest) {
        largest = v;
        p = i;
      }
    }
    pivots[k] = p;
    if (largest == 0.0) return k + 1;
    if (p != k) {
      for (int j = 0; j < n; ++j)
        std::swap(a[static_cast<long>(j) * n + k], a[static_cast<long>(j) * n + p]);
    }
    const double inverse = 1.0 / col_k[k];
    for (int i = k + 1; i < n; ++i) col_k[i] *= inverse;
    // rank-one update of the trailing columns; a zero multiplier leaves its column unchanged
    for (int j = k + 1; j < n; ++j) {
      double* col_j = a + static_cast<long>(j) * n;
      const double m = col_j[k];
      if (m == 0.0) continue;
      for (int i = k + 1; i < n; ++i) col_j[i] -= m * col_k[i];
    }
  }
  return 0;
}

void DenseLuSolve(const double* lu, int n, const int* pivots, double* b) {
  for (int k = 0; k < n; ++k) {
    if (pivots[k] != k) std::swap(b[k], b[pivots[k]]);
  }
  // forward substitution with the unit lower factor, by columns
  for (int j = 0; j < n; ++j) {
    const double x_j = b[j];
    if (x_j == 0.0) continue;
    const double* col_j = lu + static_cast<long>(j) * n;
    for (int i = j + 1; i < n; ++i) b[i] -= x_j * col_j[i];
  }
  // back substitution with the upper factor, by columns
  for (int j = n - 1; j >= 0; --j) {
    const double* col_j = lu + static_cast<long>(j) * n;
    b[j] /= col_j[j];
    const double x_j = b[j];
    if (x_j == 0.0) continue;
    for (int i = 0; i < j; ++i) b[i] -= x_j * col_j[i];
  }
}

}  // namespace awdsim
