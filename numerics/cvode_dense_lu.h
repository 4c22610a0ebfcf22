#pragma once
/// @file
/// A dense SUNMatrix over one Eigen::MatrixXd, and a SUNLinearSolver that factorises it with
/// Eigen's LU with partial pivoting, for CvodeSolver (CvodeLinearSolver::kDenseLu).
///
/// Why: CVODE's dense path forms M = I − γ·J at every linear-solver setup (a copy of the saved
/// Jacobian, then scale-add-identity) and factorises it; SUNDIALS' own dense matrix does the
/// copy and the scale-add element by element through column pointers, and its LU is a plain
/// column loop. Here the matrix operations are Eigen expressions on contiguous storage and the
/// LU is Eigen's (blocked, vectorised); bench/README.md measures both side by side. The results
/// agree with SUNDIALS' dense solver to rounding.
///
/// Both objects follow SUNDIALS' generic interfaces (sundials_matrix.h, sundials_linearsolver.h):
/// ids SUNMATRIX_CUSTOM and SUNLINEARSOLVER_CUSTOM, type SUNLINEARSOLVER_DIRECT. Setup returns
/// SUNLS_LUFACT_FAIL (recoverable: CVODE retries with a smaller step) for a singular or
/// non-finite matrix. Nothing allocates after construction.

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace awdsim {

/// A new n×n matrix, zeroed; nullptr if out of memory. Destroy with SUNMatDestroy.
SUNMatrix NewContiguousDenseMatrix(int n, SUNContext context);

/// The column-major data of a matrix from NewContiguousDenseMatrix (n·n doubles).
double* ContiguousDenseData(SUNMatrix matrix);

/// A new LU solver for n×n matrices from NewContiguousDenseMatrix; nullptr if out of memory.
/// Free with SUNLinSolFree.
SUNLinearSolver NewDenseLuSolver(int n, SUNContext context);

}  // namespace awdsim
