// [fluid.flow]: the analytic flow of a particle case. Keys per flow type are documented in
// docs/case-reference.md.
#include <stdexcept>

#include "sim/cases/named_choice.hpp"
#include "sim/cases/particle_case.hpp"
#include "flows/flow_kind.hpp"

namespace riley::sim {

using io::NumberRule;

std::unique_ptr<flows::FlowField> read_flow(io::CaseFile& c,
                                            const particles::FluidProperties& fluid) {
  const std::string k = "fluid.flow.";
  const flows::FlowKind kind =
      read_choice(c, k + "type", flows::FlowKind::uniform, flows::flow_kind_names);
  flows::FlowParameters parameters = flows::default_parameters(kind);
  switch (kind) {
    case flows::FlowKind::uniform: {
      auto& p = std::get<flows::UniformFlowParameters>(parameters);
      p.velocity = c.vector3(k + "velocity", p.velocity, NumberRule::any(), "m/s");
      p.length_scale = c.number(k + "length_scale", p.length_scale, NumberRule::positive(), "m");
      break;
    }
    case flows::FlowKind::solid_body_rotation: {
      auto& p = std::get<flows::SolidBodyRotationParameters>(parameters);
      p.angular_velocity =
          c.vector3(k + "angular_velocity", p.angular_velocity, NumberRule::any(), "rad/s");
      p.axis_point = c.vector3(k + "center", p.axis_point, NumberRule::any(), "m");
      p.length_scale = c.number(k + "length_scale", p.length_scale, NumberRule::positive(), "m");
      break;
    }
    case flows::FlowKind::cellular: {
      auto& p = std::get<flows::CellularFlowParameters>(parameters);
      p.velocity = c.number(k + "velocity_scale", p.velocity, NumberRule::positive(), "m/s");
      p.length = c.number(k + "length_scale", p.length, NumberRule::positive(), "m");
      p.modulation_amplitude = c.number(k + "amplitude", p.modulation_amplitude, NumberRule::any());
      p.modulation_frequency =
          c.number(k + "frequency", p.modulation_frequency, NumberRule::non_negative());
      break;
    }
    case flows::FlowKind::taylor_green: {
      auto& p = std::get<flows::TaylorGreenParameters>(parameters);
      p.form = read_choice(c, k + "form", p.form, flows::taylor_green_form_names);
      p.velocity = c.number(k + "velocity_scale", p.velocity, NumberRule::positive(), "m/s");
      p.wavenumber = c.number(k + "wavenumber", p.wavenumber, NumberRule::positive(), "1/m");
      p.kinematic_viscosity = fluid.kinematic_viscosity;
      break;
    }
    case flows::FlowKind::abc: {
      auto& p = std::get<flows::AbcFlowParameters>(parameters);
      p.a = c.number(k + "a", p.a, NumberRule::any(), "m/s");
      p.b = c.number(k + "b", p.b, NumberRule::any(), "m/s");
      p.c = c.number(k + "c", p.c, NumberRule::any(), "m/s");
      p.wavenumber = c.number(k + "wavenumber", p.wavenumber, NumberRule::positive(), "1/m");
      p.decaying = c.flag(k + "decaying", p.decaying);
      p.kinematic_viscosity = fluid.kinematic_viscosity;
      break;
    }
    case flows::FlowKind::oscillating: {
      auto& p = std::get<flows::OscillatingFlowParameters>(parameters);
      p.direction = c.vector3(k + "direction", p.direction, NumberRule::any());
      if (p.direction.norm() == 0) c.fail(k + "direction", "must not be the zero vector");
      p.mean_velocity = c.number(k + "mean_velocity", p.mean_velocity, NumberRule::any(), "m/s");
      p.amplitude = c.number(k + "amplitude", p.amplitude, NumberRule::any(), "m/s");
      p.angular_frequency =
          c.number(k + "angular_frequency", p.angular_frequency, NumberRule::positive(), "rad/s");
      p.phase = c.number(k + "phase", p.phase, NumberRule::any(), "rad");
      break;
    }
  }
  try {
    return flows::make_flow(parameters);
  } catch (const std::invalid_argument& e) {
    c.fail(k + "type", e.what());
  }
}

}  // namespace riley::sim
