#include "fem/linear_solver.hpp"

#include <fmt/format.h>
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

// The value of option `name` under `prefix`, or "" if it is not set.
std::string option_value(const std::string& prefix, const char* name) {
  char value[256] = {};
  PetscBool set = PETSC_FALSE;
  check_petsc(PetscOptionsGetString(nullptr, prefix.c_str(), name, value, sizeof value, &set),
              "PetscOptionsGetString");
  return set ? std::string(value) : std::string();
}

// Block storage (SeqBAIJ) or scalar storage (SeqAIJ) for the matrix: "-mat_type baij" or
// "-mat_type aij" in the options decides; without it, block storage for PETSc's own ILU (whose
// block kernels make it faster), scalar storage for every other preconditioner (fieldsplit,
// hypre, GAMG, LU, external factorization packages).
bool uses_block_storage(const std::string& prefix) {
  const std::string mat_type = option_value(prefix, "-mat_type");
  if (mat_type == "baij" || mat_type == "seqbaij") return true;
  if (!mat_type.empty()) return false;  // aij or seqaij (parse_petsc_options checks it)
  // (PETSc 3.18 also factors SeqBAIJ in LU, but not with -pc_factor_shift_type.)
  return option_value(prefix, "-pc_type") == "ilu" &&
         option_value(prefix, "-pc_factor_mat_solver_type").empty();
}

// Copies the values of `matrix` into the PETSc SeqBAIJ matrix `block_matrix` on the node graph:
// block after block along each node row, each block × block block stored column by column.
void copy_block_values(const BlockCsrMatrix& matrix, Mat block_matrix) {
  const BlockPattern& pattern = matrix.pattern();
  const std::span<const Index> offsets = pattern.node_graph_offsets();
  const std::vector<double>& values = matrix.values();
  const int b = pattern.block();
  PetscScalar* blocks = nullptr;
  check_petsc(MatSeqBAIJGetArray(block_matrix, &blocks), "MatSeqBAIJGetArray");
#pragma omp parallel for schedule(static)
  for (Index r = 0; r < pattern.node_count(); ++r) {
    const Index degree = offsets[r + 1] - offsets[r];
    for (Index k = 0; k < degree; ++k) {
      PetscScalar* block = blocks + static_cast<std::size_t>(b * b) * (offsets[r] + k);
      for (int i = 0; i < b; ++i) {
        for (int j = 0; j < b; ++j) block[j * b + i] = values[pattern.entry(r, k, i, j)];
      }
    }
  }
  check_petsc(MatSeqBAIJRestoreArray(block_matrix, &blocks), "MatSeqBAIJRestoreArray");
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
    if (!result.empty() && result.back().first == "-mat_type" && !starts_option(token)) {
      if (token != "aij" && token != "seqaij" && token != "baij" && token != "seqbaij") {
        throw core::InputError(
            "petsc_options",
            "-mat_type " + token + ": expected aij (scalar storage) or baij (block storage)");
      }
    }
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
  // Block storage (PETSc SeqBAIJ, one dense block per pair of neighbouring nodes): PETSc's
  // matrix holds a copy of the values of `source` in block order, refreshed by matrix_changed().
  bool block_storage = false;
  const BlockCsrMatrix* source = nullptr;
  double copy_seconds = 0.0;     // of the last copy, reported with the next set-up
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
  impl_->source = &matrix;
  impl_->block_storage = pattern.block() > 1 && uses_block_storage(prefix_);
  if (impl_->block_storage) {
    check_petsc(MatCreate(PETSC_COMM_SELF, &impl_->matrix), "MatCreate");
    check_petsc(MatSetSizes(impl_->matrix, n, n, n, n), "MatSetSizes");
    check_petsc(MatSetType(impl_->matrix, MATSEQBAIJ), "MatSetType");
    check_petsc(MatSeqBAIJSetPreallocationCSR(impl_->matrix, pattern.block(),
                                              pattern.node_graph_offsets().data(),
                                              pattern.node_graph_items().data(), nullptr),
                "MatSeqBAIJSetPreallocationCSR");
    copy_block_values(matrix, impl_->matrix);
  } else {
    // PETSc takes non-const pointers but does not write to the pattern of a SeqAIJ matrix
    // created from arrays; the arrays are shared, not copied.
    check_petsc(MatCreateSeqAIJWithArrays(PETSC_COMM_SELF, n, n,
                                          const_cast<PetscInt*>(pattern.row_offsets().data()),
                                          const_cast<PetscInt*>(pattern.columns().data()),
                                          matrix.values().data(), &impl_->matrix),
                "MatCreateSeqAIJWithArrays");
    // The node blocks, for the preconditioners that use them (GAMG aggregation, point-block
    // relaxation).
    check_petsc(MatSetBlockSize(impl_->matrix, pattern.block()), "MatSetBlockSize");
  }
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
  if (impl_->block_storage) {
    core::WallTimer timer;
    copy_block_values(*impl_->source, impl_->matrix);
    impl_->copy_seconds = timer.seconds();
  }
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
  report.setup_seconds = timer.seconds() + impl_->copy_seconds;
  impl_->copy_seconds = 0.0;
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
  const std::string storage = impl_->block_storage ? fmt::format("block storage (SeqBAIJ, {0}×{0})",
                                                                 impl_->pattern->block())
                                                   : std::string("scalar storage (SeqAIJ)");
  return std::string("KSP ") + (ksp_type ? ksp_type : "?") + ", PC " + (pc_type ? pc_type : "?") +
         ", " + storage;
}

std::size_t LinearSolver::matrix_copy_bytes() const {
  if (!impl_->block_storage) return 0;
  const BlockPattern& pattern = *impl_->pattern;
  return pattern.nonzero_count() * sizeof(PetscScalar) +
         (pattern.node_graph_items().size() + pattern.node_graph_offsets().size()) *
             sizeof(PetscInt);
}

}  // namespace riley::fem
