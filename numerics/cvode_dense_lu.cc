#include "numerics/cvode_dense_lu.h"

#include <sundials/sundials_nvector.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <new>

namespace awdsim {
namespace {

// ---- the matrix: one Eigen::MatrixXd, column-major ----

struct MatrixContent {
  Eigen::MatrixXd m;
};

Eigen::MatrixXd& Data(SUNMatrix a) { return static_cast<MatrixContent*>(a->content)->m; }

SUNMatrix_ID MatrixGetId(SUNMatrix) { return SUNMATRIX_CUSTOM; }

SUNMatrix MatrixClone(SUNMatrix a) {
  return NewContiguousDenseMatrix(static_cast<int>(Data(a).rows()), a->sunctx);
}

void MatrixDestroy(SUNMatrix a) {
  if (a == nullptr) return;
  delete static_cast<MatrixContent*>(a->content);
  a->content = nullptr;
  SUNMatFreeEmpty(a);
}

int MatrixZero(SUNMatrix a) {
  Data(a).setZero();
  return SUNMAT_SUCCESS;
}

// B = A (same size: no allocation)
int MatrixCopy(SUNMatrix a, SUNMatrix b) {
  if (Data(a).rows() != Data(b).rows()) return SUNMAT_ILL_INPUT;
  Data(b) = Data(a);
  return SUNMAT_SUCCESS;
}

// A = c·A + I
int MatrixScaleAddI(realtype c, SUNMatrix a) {
  Eigen::MatrixXd& m = Data(a);
  m *= c;
  m.diagonal().array() += 1.0;
  return SUNMAT_SUCCESS;
}

int MatrixSpace(SUNMatrix a, long* real_words, long* int_words) {
  *real_words = static_cast<long>(Data(a).size());
  *int_words = 2;
  return SUNMAT_SUCCESS;
}

// ---- the solver: Eigen's LU with partial pivoting, its storage kept across setups ----

struct SolverContent {
  explicit SolverContent(int n) : lu(n), x(n) {}
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd x;  // the solution, before it is copied into CVODE's vector
  sunindextype last_flag{0};
};

SolverContent& Content(SUNLinearSolver s) { return *static_cast<SolverContent*>(s->content); }

SUNLinearSolver_Type SolverGetType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID SolverGetId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

int SolverInitialize(SUNLinearSolver s) {
  Content(s).last_flag = 0;
  return SUNLS_SUCCESS;
}

int SolverSetup(SUNLinearSolver s, SUNMatrix a) {
  SolverContent& c = Content(s);
  if (a == nullptr || Data(a).rows() != c.x.size()) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  // a non-finite entry (a Jacobian from a right-hand side that overflowed) or an exactly
  // singular matrix: recoverable, CVODE retries with a smaller step
  if (!Data(a).allFinite()) {
    c.last_flag = -1;
    return SUNLS_LUFACT_FAIL;
  }
  c.lu.compute(Data(a));  // same size as before: Eigen reuses its storage
  const auto pivots = c.lu.matrixLU().diagonal().array();
  if ((pivots == 0.0).any()) {
    Eigen::Index column = 0;
    (pivots == 0.0).cast<int>().maxCoeff(&column);
    c.last_flag = static_cast<sunindextype>(column) + 1;  // as SUNDIALS' dense LU reports it
    return SUNLS_LUFACT_FAIL;
  }
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int SolverSolve(SUNLinearSolver s, SUNMatrix /*a: factorised in setup*/, N_Vector x, N_Vector b,
                realtype /*tol*/) {
  SolverContent& c = Content(s);
  double* xd = N_VGetArrayPointer(x);
  const double* bd = N_VGetArrayPointer(b);
  if (xd == nullptr || bd == nullptr) {
    c.last_flag = SUNLS_MEM_NULL;
    return SUNLS_MEM_NULL;
  }
  const Eigen::Index n = c.x.size();
  c.x = c.lu.solve(Eigen::Map<const Eigen::VectorXd>(bd, n));
  Eigen::Map<Eigen::VectorXd>(xd, n) = c.x;  // x and b may be the same vector
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype SolverLastFlag(SUNLinearSolver s) { return Content(s).last_flag; }

int SolverSpace(SUNLinearSolver s, long* real_words, long* int_words) {
  const long n = static_cast<long>(Content(s).x.size());
  *real_words = n * n + n;
  *int_words = 2 * n;
  return SUNLS_SUCCESS;
}

int SolverFree(SUNLinearSolver s) {
  if (s == nullptr) return SUNLS_SUCCESS;
  delete static_cast<SolverContent*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNMatrix NewContiguousDenseMatrix(int n, SUNContext context) {
  SUNMatrix a = SUNMatNewEmpty(context);
  if (a == nullptr) return nullptr;
  a->ops->getid = MatrixGetId;
  a->ops->clone = MatrixClone;
  a->ops->destroy = MatrixDestroy;
  a->ops->zero = MatrixZero;
  a->ops->copy = MatrixCopy;
  a->ops->scaleaddi = MatrixScaleAddI;
  a->ops->space = MatrixSpace;
  try {
    a->content = new MatrixContent{Eigen::MatrixXd::Zero(n, n)};
  } catch (const std::bad_alloc&) {
    SUNMatFreeEmpty(a);
    return nullptr;
  }
  return a;
}

double* ContiguousDenseData(SUNMatrix matrix) { return Data(matrix).data(); }

SUNLinearSolver NewDenseLuSolver(int n, SUNContext context) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (s == nullptr) return nullptr;
  s->ops->gettype = SolverGetType;
  s->ops->getid = SolverGetId;
  s->ops->initialize = SolverInitialize;
  s->ops->setup = SolverSetup;
  s->ops->solve = SolverSolve;
  s->ops->lastflag = SolverLastFlag;
  s->ops->space = SolverSpace;
  s->ops->free = SolverFree;
  try {
    s->content = new SolverContent(n);
  } catch (const std::bad_alloc&) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  return s;
}

}  // namespace awdsim
