#include "fem/petsc_session.hpp"

#include <petscsys.h>

#include <cstdlib>
#include <mutex>
#include <string>

#include "core/error.hpp"

// Open MPI (under PETSc) keeps allocations from MPI_Init to the end of the process and loads
// components with dlopen; LeakSanitizer would report them as leaks of every program that solves
// a linear system. These suppressions name only MPI's own libraries, and full unwinding is needed
// for the library frames to be found (fast unwinding stops in dlopen'ed components).
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libopen-pal\nleak:libopen-rte\nleak:libmpi\nleak:libpmix\nleak:libhwloc\n"
         "leak:libevent\n";
}
extern "C" const char* __asan_default_options() {
  return "fast_unwind_on_malloc=0:print_suppressions=0";
}
#endif

namespace riley::fem {
namespace {

std::once_flag petsc_once;

void finalize_petsc() {
  PetscBool finalized = PETSC_FALSE;
  PetscFinalized(&finalized);
  if (!finalized) PetscFinalize();
}

}  // namespace

void ensure_petsc_initialized() {
  std::call_once(petsc_once, [] {
    PetscBool initialized = PETSC_FALSE;
    PetscInitialized(&initialized);
    if (initialized) return;
    // A process not started by mpirun is an Open MPI singleton, which by default forks a
    // runtime daemon (orted) in MPI_Init: 0.25 s of the start-up of every run on this machine
    // (docs/benchmarks/fluid.md, "Start-up"). The solves use PETSC_COMM_SELF and never spawn
    // processes, so an isolated singleton is enough. A value set by the user, and every launch by
    // mpirun (whose processes are not singletons), is left as it is; other MPIs ignore it.
    setenv("OMPI_MCA_ess_singleton_isolated", "1", /*overwrite=*/0);
    // Options that must be in place before PetscInitialize.
    PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
    PetscOptionsSetValue(nullptr, "-options_left", "no");
    check_petsc(PetscInitializeNoArguments(), "PetscInitialize");
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
    std::atexit(finalize_petsc);
  });
}

void check_petsc(int code, std::string_view what) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(static_cast<PetscErrorCode>(code), &text, nullptr);
  throw core::SolverError(std::string(what) + ": PETSc error " + std::to_string(code) +
                          (text ? std::string(" (") + text + ")" : std::string()));
}

}  // namespace riley::fem
