#pragma once
// The runners of one-way coupled particle tracking in a flow on a mesh (thesis §4.5–4.6):
//   [simulation] type = "frozen_flow"  particles through a stored (steady) fluid solution, the
//                                      T-junction workflow of thesis §4.6: solve the flow once,
//                                      then many particle runs;
//   [simulation] type = "coupled"      fluid and particles advanced together (thesis Algorithm 5)
//                                      — not available yet: refused with an InputError.
// Every key is documented in docs/case-reference/coupling.md.
#include "app/run_context.hpp"
#include "io/case_file.hpp"

namespace riley::app {

int run_frozen_flow_case(io::CaseFile& c, const RunContext& context);
int run_coupled_case(io::CaseFile& c, const RunContext& context);

}  // namespace riley::app
