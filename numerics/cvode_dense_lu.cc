#include "numerics/cvode_dense_lu.h"

#include <sundials/sundials_nvector.h>

#include <algorithm>
#include <new>
#include <vector>

#include "numerics/dense_lu.h"

namespace awdsim {
namespace {

struct MatrixContent {
  int n;
  std::vector<double> data;  // column-major n×n
};

MatrixContent& Content(SUNMatrix a) { return *static_cast<MatrixContent*>(a->content); }

SUNMatrix_ID MatrixGetId(SUNMatrix) { return SUNMATRIX_CUSTOM; }

SUNMatrix MatrixClone(SUNMatrix a) { return NewContiguousDenseMatrix(Content(a).n, a->sunctx); }

void MatrixDestroy(SUNMatrix a) {
  if (a == nullptr) return;
  delete static_cast<MatrixContent*>(a->content);
  a->content = nullptr;
  SUNMatFreeEmpty(a);
}

int MatrixZero(SUNMatrix a) {
  std::fill(Content(a).data.begin(), Content(a).data.end(), 0.0);
  return SUNMAT_SUCCESS;
}

// B = A
int MatrixCopy(SUNMatrix a, SUNMatrix b) {
  if (Content(a).n != Content(b).n) return SUNMAT_ILL_INPUT;
  std::copy(Content(a).data.begin(), Content(a).data.end(), Content(b).data.begin());
  return SUNMAT_SUCCESS;
}

// A = c·A + I
int MatrixScaleAddI(realtype c, SUNMatrix a) {
  MatrixContent& m = Content(a);
  for (double& v : m.data) v *= c;
  for (int i = 0; i < m.n; ++i) m.data[static_cast<std::size_t>(i) * m.n + i] += 1.0;
  return SUNMAT_SUCCESS;
}

int MatrixSpace(SUNMatrix a, long* real_words, long* int_words) {
  *real_words = static_cast<long>(Content(a).data.size());
  *int_words = 1;
  return SUNMAT_SUCCESS;
}

struct SolverContent {
  int n;
  std::vector<int> pivots;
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
  if (a == nullptr || Content(a).n != c.n) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  const int flag = DenseLuFactor(Content(a).data.data(), c.n, c.pivots.data());
  c.last_flag = flag;
  // singular or non-finite: recoverable, CVODE retries with a smaller step
  return flag == 0 ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}

int SolverSolve(SUNLinearSolver s, SUNMatrix a, N_Vector x, N_Vector b, realtype /*tol*/) {
  SolverContent& c = Content(s);
  N_VScale(1.0, b, x);
  double* xd = N_VGetArrayPointer(x);
  if (xd == nullptr) {
    c.last_flag = SUNLS_MEM_NULL;
    return SUNLS_MEM_NULL;
  }
  DenseLuSolve(Content(a).data.data(), c.n, c.pivots.data(), xd);
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype SolverLastFlag(SUNLinearSolver s) { return Content(s).last_flag; }

int SolverSpace(SUNLinearSolver s, long* real_words, long* int_words) {
  *real_words = 0;
  *int_words = 2 + Content(s).n;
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
    a->content = new MatrixContent{n, std::vector<double>(static_cast<std::size_t>(n) * n, 0.0)};
  } catch (const std::bad_alloc&) {
    SUNMatFreeEmpty(a);
    return nullptr;
  }
  return a;
}

double* ContiguousDenseData(SUNMatrix matrix) { return Content(matrix).data.data(); }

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
    s->content = new SolverContent{n, std::vector<int>(static_cast<std::size_t>(n), 0), 0};
  } catch (const std::bad_alloc&) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  return s;
}

}  // namespace awdsim
