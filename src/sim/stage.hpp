#pragma once
// A stage of the coupled time loop (sim/simulation.hpp). A run is a composition of stages, each in
// one slot of the loop; within a step the slots run in this order (thesis Algorithms 5 and 7):
//
//   fluid              the fluid advances tⁿ⁻¹ → tⁿ (Bossak, Picard; module fem)
//   recovery           the nodal derivatives of the new fluid state, and the flow the particles
//                      see between tⁿ⁻¹ and tⁿ (module recovery, coupling::MeshFlow)
//   particles          the particle substeps to tⁿ: Maxey–Riley forces, history, DEM contacts
//   backward_coupling  particle volume and force projected onto the fluid (two-way coupling;
//                      no stage fills it yet: every run is one-way)
//   outputs            what is due after the step (CSV rows, VTU/VTP files)
//   checkpoints        the state of the run (no stage fills it yet)
//
// The physics slots see StepState::last == false; the outputs and checkpoints slots see whether
// the run ends after this step (its last step, or an interrupt: the step is finished first).
#include <array>
#include <string_view>

namespace riley::sim {

enum class Slot { fluid, recovery, particles, backward_coupling, outputs, checkpoints };
inline constexpr std::array<std::string_view, 6> slot_names{
    "fluid", "recovery", "particles", "backward_coupling", "outputs", "checkpoints"};

struct StepState {
  long step = 0;             // steps done: 0 before the first, n during and after step n
  double time = 0;           // t at the end of step n (s); the start time at step 0
  bool last = false;         // the run ends after this step (outputs and checkpoints only)
  bool interrupted = false;  // ... because of Ctrl-C or SIGTERM
};

class Stage {
 public:
  virtual ~Stage() = default;
  // The phase its wall time is counted in (the summary line splits the run by phase).
  virtual std::string_view phase() const = 0;
  // Before the first step, after the case is validated and the output directory made: the
  // initial state's outputs.
  virtual void start(const StepState&) {}
  // Step n (state.step): the stage's part of tⁿ⁻¹ → tⁿ.
  virtual void step(const StepState&) {}
  // After the last step (done or interrupted), in slot order: final outputs.
  virtual void finish(const StepState&) {}
  // A step failed with core::SolverError: write what helps to see why (it is rethrown after).
  virtual void fail(const StepState&) {}
};

}  // namespace riley::sim
