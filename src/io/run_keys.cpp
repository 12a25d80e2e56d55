#include "io/run_keys.hpp"

namespace riley::io {

const core::NumberKey& time_start_key() {
  static const core::NumberKey key{"time.start", 0.0, core::NumberRule::any(), "s",
                                   "start time t₀"};
  return key;
}

const core::NumberKey& time_end_key() {
  static const core::NumberKey key{"time.end", core::required, core::NumberRule::any(), "s",
                                   "end time (> start; not read by a steady fluid solve)"};
  return key;
}

const core::NumberKey& time_step_key() {
  static const core::NumberKey key{
      "time.step", core::required, core::NumberRule::positive(), "s",
      "time step Δt: of the particles (particles, dem, frozen_flow: below the drag's response "
      "time τ_D at the largest slip expected, the drag is explicit, thesis §3.4; a warning above "
      "0.2 τ_D), of the fluid (fluid, coupled: coupled runs need a whole number of steps)"};
  return key;
}

const core::NumberKey& fluid_density_key() {
  static const core::NumberKey key{"fluid.density", core::required, core::NumberRule::positive(),
                                   "kg/m^3", "fluid density ρ_f"};
  return key;
}

const core::NumberKey& fluid_viscosity_key() {
  static const core::NumberKey key{
      "fluid.viscosity", core::required, core::NumberRule::positive(), "m^2/s",
      "**kinematic** viscosity ν; μ = ρ_f ν (a fluid run reads it for rheology = \"newtonian\")"};
  return key;
}

const core::TextKey& output_directory_key() {
  static const core::TextKey key{"output.directory", core::computed_default("out/<case file name>"),
                                 "output directory (created); --output DIR sets it"};
  return key;
}

}  // namespace riley::io
