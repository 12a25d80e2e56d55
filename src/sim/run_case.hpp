#pragma once
// The library's entry point of a run (`riley run`, tests, later Python): the case's
// [simulation] type picks the run type (sim/run_type_registry.hpp), which composes the
// Simulation; its loop runs and the exit status comes back (0, or 130/143 after Ctrl-C/SIGTERM).
// Bad input throws core::InputError before anything is written; a failed computation throws
// core::SolverError.
#include "io/case_file.hpp"

namespace riley::sim {

struct RunSettings {
  bool quiet = false;  // no report or progress on stderr
  int threads = 0;     // OpenMP threads (0: all cores)
};

// The output directory is output.directory (--output sets it), by default out/<case file stem>.
int run_case(io::CaseFile& c, const RunSettings& settings);

}  // namespace riley::sim
