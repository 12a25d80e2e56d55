#pragma once
// The case keys every run type shares: the time axis, the fluid's density and viscosity, and the
// output directory (their readers are in the modules that use them: sim/cases, fem/fluid_case).
#include "core/case_keys.hpp"

namespace riley::io {

const core::NumberKey& time_start_key();
const core::NumberKey& time_end_key();
const core::NumberKey& time_step_key();
const core::NumberKey& fluid_density_key();
const core::NumberKey& fluid_viscosity_key();
const core::TextKey& output_directory_key();

}  // namespace riley::io
