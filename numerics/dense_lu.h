#pragma once
/// @file
/// Dense LU factorisation with partial pivoting (LAPACK's unblocked getf2 ordering: the pivot is
/// the first entry of largest magnitude in the column), and the solve with its factors, for
/// the small stiff systems CVODE's Newton iteration solves (the driveline: 23–27 states).
///
/// Storage is column-major, n×n, contiguous (an Eigen::MatrixXd's data()). The factors
/// overwrite the matrix: L strictly below the diagonal (unit diagonal implied), U on and above.
/// pivots[k] is the row swapped with row k at step k (0-based).
///
/// Why not SUNDIALS' dense solver or Eigen's PartialPivLU: both are general; this one skips
/// the updates whose multiplier is exactly zero, which a driveline Jacobian is mostly made of
/// (a state couples to a handful of neighbours), and its inner loops run over contiguous
/// columns the compiler vectorises. Skipping an exact zero multiplier changes no result, bit
/// for bit, except that a NaN or infinity in the skipped column does not spread; the factor
/// therefore refuses a matrix with a non-finite entry (bench/README.md measures the speed).

namespace awdsim {

/// Factorises a in place. Returns 0 on success; k + 1 if the pivot of column k is exactly
/// zero (a singular matrix: the factors are then incomplete); −1 if a holds a NaN or an
/// infinity. Allocates nothing.
int DenseLuFactor(double* a, int n, int* pivots);

/// Solves A·x = b with the factors of DenseLuFactor; b is overwritten with x. Allocates nothing.
void DenseLuSolve(const double* lu, int n, const int* pivots, double* b);

}  // namespace awdsim
