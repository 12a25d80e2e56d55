#include "fem/linear_solver.hpp"

#include <petscksp.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <type_traits>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "fem/petsc_session.hpp"

namespace riley::fem {

const char* const kDefaultFluidSolverOptions =
    "-ksp_type gmres -ksp_gmres_restart 100 -ksp_rtol 1e-6 -ksp_max_it 2000 -pc_type ilu "
    "-pc_factor_mat_ordering_type rcm";

namespace {

std::atomic<int> solver_counter{0};

bool starts_option(const std::string& token) {
  if (token.size() < 2 || token[0] != '-') return false;
  const char c = token[1];
  return !(std::isdigit(static_cast<unsigned char>(c)) || c == '.');
}

}  // namespace

std::vector<std::pair<std::string, std::string>> parse_petsc_options(const std::string& options) {
  std::vector<std::string> tokens;
  std::string current;
  for (const char c : options) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!current.empty()) tokens.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) tokens.push_back(std::move(current));
  std::vector<std::pair<std::string, std::string>> result;
  for (const auto& token : tokens) {
    if (starts_option(token)) {
      result.emplace_back(token, "");
    } else if (!result.empty() && result.back().second.empty()) {
      result.back().second = token;
    } else {
      throw core::InputError("petsc_options", "value '" + token +
                                                  "' does not follow an option name (options "
                                                  "start with '-', e.g. \"-ksp_type gmres\")");
    }
  }
  return result;
}

struct LinearSolver::Impl {
  const BlockPattern* pattern = nullptr;
  Mat matrix = nullptr;
  KSP ksp = nullptr;
  Vec rhs = nullptr, solution = nullptr;
  IS velocity_dofs = nullptr, pressure_dofs = nullptr;
  MatNullSpace null_space = nullptr;
  Vec null_vector = nullptr;
  bool fields_set = false;
  std::vector<double> rhs_copy;  // KSP may project the right-hand side in place

  ~Impl() {
    if (null_space) MatNullSpaceDestroy(&null_space);
    if (null_vector) VecDestroy(&null_vector);
    if (velocity_dofs) ISDestroy(&velocity_dofs);
    if (pressure_dofs) ISDestroy(&pressure_dofs);
    if (rhs) VecDestroy(&rhs);
    if (solution) VecDestroy(&solution);
    if (ksp) KSPDestroy(&ksp);
    if (matrix) MatDestroy(&matrix);
  }
};

LinearSolver::LinearSolver(const BlockPattern& pattern, const std::string& options)
    : impl_(std::make_unique<Impl>()) {
  ensure_petsc_initialized();
  impl_->pattern = &pattern;
  prefix_ = "riley" + std::to_string(solver_counter.fetch_add(1)) + "_";
  for (const auto& [name, value] : parse_petsc_options(options)) {
    const std::string prefixed = "-" + prefix_ + name.substr(1);
    check_petsc(
        PetscOptionsSetValue(nullptr, prefixed.c_str(), value.empty() ? nullptr : value.c_str()),
        "PetscOptionsSetValue " + name);
  }
  const PetscInt n = pattern.row_count();
  check_petsc(KSPCreate(PETSC_COMM_SELF, &impl_->ksp), "KSPCreate");
  check_petsc(KSPSetOptionsPrefix(impl_->ksp, prefix_.c_str()), "KSPSetOptionsPrefix");
  check_petsc(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n, nullptr, &impl_->rhs), "VecCreate");
  check_petsc(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n, nullptr, &impl_->solution), "VecCreate");
  // Fields for PCFIELDSPLIT: velocity components and pressure, interleaved per node.
  const int block = pattern.block();
  std::vector<PetscInt> u, p;
  u.reserve(static_cast<std::size_t>(pattern.node_count()) * (block - 1));
  p.reserve(static_cast<std::size_t>(pattern.node_count()));
  for (PetscInt node = 0; node < pattern.node_count(); ++node) {
    for (int c = 0; c < block - 1; ++c) u.push_back(node * block + c);
    p.push_back(node * block + block - 1);
  }
  check_petsc(ISCreateGeneral(PETSC_COMM_SELF, static_cast<PetscInt>(u.size()), u.data(),
                              PETSC_COPY_VALUES, &impl_->velocity_dofs),
              "ISCreateGeneral");
  check_petsc(ISCreateGeneral(PETSC_COMM_SELF, static_cast<PetscInt>(p.size()), p.data(),
                              PETSC_COPY_VALUES, &impl_->pressure_dofs),
              "ISCreateGeneral");
}

LinearSolver::~LinearSolver() = default;

void LinearSolver::set_matrix(BlockCsrMatrix& matrix) {
  const BlockPattern& pattern = *impl_->pattern;
  static_assert(std::is_same_v<PetscInt, Index>, "PETSc must use 32-bit indices");
  const PetscInt n = pattern.row_count();
  // PETSc takes non-const pointers but does not write to the pattern of a SeqAIJ matrix
  // created from arrays; the arrays are shared, not copied.
  check_petsc(MatCreateSeqAIJWithArrays(PETSC_COMM_SELF, n, n,
                                        const_cast<PetscInt*>(pattern.row_offsets().data()),
                                        const_cast<PetscInt*>(pattern.columns().data()),
                                        matrix.values().data(), &impl_->matrix),
              "MatCreateSeqAIJWithArrays");
  check_petsc(KSPSetOperators(impl_->ksp, impl_->matrix, impl_->matrix), "KSPSetOperators");
  check_petsc(KSPSetFromOptions(impl_->ksp), "KSPSetFromOptions");
  PC pc = nullptr;
  check_petsc(KSPGetPC(impl_->ksp, &pc), "KSPGetPC");
  PetscBool is_fieldsplit = PETSC_FALSE;
  check_petsc(
      PetscObjectTypeCompare(reinterpret_cast<PetscObject>(pc), PCFIELDSPLIT, &is_fieldsplit),
      "PetscObjectTypeCompare");
  if (is_fieldsplit) {
    check_petsc(PCFieldSplitSetIS(pc, "u", impl_->velocity_dofs), "PCFieldSplitSetIS u");
    check_petsc(PCFieldSplitSetIS(pc, "p", impl_->pressure_dofs), "PCFieldSplitSetIS p");
    impl_->fields_set = true;
  }
}

void LinearSolver::matrix_changed() {
  // Assembly of a matrix on fixed arrays only marks it changed (PETSc's object state), so
  // that the preconditioner is rebuilt.
  check_petsc(MatAssemblyBegin(impl_->matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check_petsc(MatAssemblyEnd(impl_->matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  check_petsc(KSPSetOperators(impl_->ksp, impl_->matrix, impl_->matrix), "KSPSetOperators");
}

void LinearSolver::set_constant_pressure_null_space(bool enabled) {
  if (!enabled) {
    check_petsc(MatSetNullSpace(impl_->matrix, nullptr), "MatSetNullSpace");
    check_petsc(MatSetTransposeNullSpace(impl_->matrix, nullptr), "MatSetTransposeNullSpace");
    return;
  }
  if (!impl_->null_space) {
    const BlockPattern& pattern = *impl_->pattern;
    check_petsc(VecCreateSeq(PETSC_COMM_SELF, pattern.row_count(), &impl_->null_vector),
                "VecCreateSeq");
    check_petsc(VecSet(impl_->null_vector, 0.0), "VecSet");
    const double value = 1.0 / std::sqrt(static_cast<double>(pattern.node_count()));
    for (PetscInt node = 0; node < pattern.node_count(); ++node) {
      check_petsc(VecSetValue(impl_->null_vector, node * pattern.block() + pattern.block() - 1,
                              value, INSERT_VALUES),
                  "VecSetValue");
    }
    check_petsc(VecAssemblyBegin(impl_->null_vector), "VecAssemblyBegin");
    check_petsc(VecAssemblyEnd(impl_->null_vector), "VecAssemblyEnd");
    check_petsc(MatNullSpaceCreate(PETSC_COMM_SELF, PETSC_FALSE, 1, &impl_->null_vector,
                                   &impl_->null_space),
                "MatNullSpaceCreate");
  }
  check_petsc(MatSetNullSpace(impl_->matrix, impl_->null_space), "MatSetNullSpace");
  check_petsc(MatSetTransposeNullSpace(impl_->matrix, impl_->null_space),
              "MatSetTransposeNullSpace");
}

LinearSolveReport LinearSolver::solve(std::span<const double> rhs, std::span<double> solution) {
  LinearSolveReport report;
  double norm2 = 0.0;
  for (const double v : rhs) norm2 += v * v;
  report.initial_residual = std::sqrt(norm2);
  impl_->rhs_copy.assign(rhs.begin(), rhs.end());
  check_petsc(VecPlaceArray(impl_->rhs, impl_->rhs_copy.data()), "VecPlaceArray");
  check_petsc(VecPlaceArray(impl_->solution, solution.data()), "VecPlaceArray");
  check_petsc(VecSet(impl_->solution, 0.0), "VecSet");
  core::WallTimer timer;
  int code = KSPSetUp(impl_->ksp);
  report.setup_seconds = timer.seconds();
  timer.restart();
  if (code == 0) code = KSPSolve(impl_->ksp, impl_->rhs, impl_->solution);
  report.solve_seconds = timer.seconds();
  VecResetArray(impl_->rhs);
  VecResetArray(impl_->solution);
  check_petsc(code, "KSPSolve");
  PetscInt iterations = 0;
  KSPGetIterationNumber(impl_->ksp, &iterations);
  PetscReal residual = 0.0;
  KSPGetResidualNorm(impl_->ksp, &residual);
  KSPConvergedReason reason;
  KSPGetConvergedReason(impl_->ksp, &reason);
  report.iterations = static_cast<int>(iterations);
  report.final_residual = static_cast<double>(residual);
  report.converged = reason > 0;
  report.reason = KSPConvergedReasons[reason];
  return report;
}

std::string LinearSolver::describe() const {
  KSPType ksp_type = nullptr;
  PCType pc_type = nullptr;
  PC pc = nullptr;
  KSPGetType(impl_->ksp, &ksp_type);
  KSPGetPC(impl_->ksp, &pc);
  PCGetType(pc, &pc_type);
  return std::string("KSP ") + (ksp_type ? ksp_type : "?") + ", PC " + (pc_type ? pc_type : "?");
}

}  // namespace riley::fem
