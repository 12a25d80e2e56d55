// `riley check` on case files: the examples of the thesis (examples/candelier,
// examples/cellular_flow) and the [validity] keys.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "app/check_command.hpp"
#include "sim/cases/validity_case.hpp"
#include "core/error.hpp"
#include "io/case_file.hpp"

namespace riley::app {
namespace {

using sim::assess_particle_case;
using sim::ParticleCase;
using sim::read_particle_case;
using sim::read_validity_hints;
using sim::ValidityHints;

std::filesystem::path source_dir() {
  const char* dir = std::getenv("RILEY_SOURCE_DIR");
  return dir ? std::filesystem::path(dir) : std::filesystem::path(RILEY_TEST_SOURCE_DIR);
}

std::vector<validity::Report> reports_of(io::CaseFile c) {
  const ParticleCase pc = read_particle_case(c);
  const ValidityHints hints = read_validity_hints(c);
  return assess_particle_case(pc, hints);
}

std::string run_and_capture(const CheckOptions& options) {
  testing::internal::CaptureStdout();
  const int status = run_check_command(options);
  std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(status, 0);
  return out;
}

TEST(CheckCommand, CandelierExample) {
  const auto reports =
      reports_of(io::CaseFile::load(source_dir() / "examples/candelier/case.toml"));
  ASSERT_EQ(reports.size(), 1u);
  const validity::Report& r = reports[0];
  // The scales of the solid-body rotation (U = ΩL, L = 1 m, T = 1/Ω = 1 s) and St = 0.4.
  EXPECT_EQ(r.input.flow.velocity, 1.0);
  EXPECT_EQ(r.input.flow.time, 1.0);
  EXPECT_NEAR(r.numbers_used.stokes, 0.4, 0.4 * 2e-6);
  EXPECT_TRUE(r.input.forces.history);
  // History F_H/F_D = 3√0.1 = 0.949: needed (its Basset form is outside its validity, Re_p = 6.7).
  EXPECT_EQ(r.verdict(validity::Force::history).importance, validity::Importance::needed);
  EXPECT_NEAR(r.verdict(validity::Force::history).size_vs_drag, 0.9486833, 1e-6);
  EXPECT_EQ(r.criterion(validity::CriterionId::solid_fraction).status,
            validity::Status::not_applicable);  // one particle
}

TEST(CheckCommand, CellularFlowExampleWithHistoryOff) {
  // The case run without history (--set forces.history.method=none): the report flags it.
  const std::vector<std::string> off{"forces.history.method=none"};
  const auto reports =
      reports_of(io::CaseFile::load(source_dir() / "examples/cellular_flow/case.toml", off));
  ASSERT_EQ(reports.size(), 1u);
  const validity::Report& r = reports[0];
  EXPECT_EQ(*r.input.particle.count, 10000.0);             // the 100 × 100 lattice
  EXPECT_NEAR(r.numbers_used.slip.settling, 0.172, 5e-4);  // Table 3.1's W_ter
  const validity::ForceVerdict& history = r.verdict(validity::Force::history);
  EXPECT_FALSE(history.enabled);
  EXPECT_EQ(history.importance, validity::Importance::needed);
  EXPECT_NEAR(history.size_vs_drag, 0.6873644, 1e-6);
  EXPECT_NE(history.verdict, validity::Verdict::negligible);
  EXPECT_EQ(r.verdict(validity::Force::faxen).verdict, validity::Verdict::negligible);
}

TEST(CheckCommand, ValidityKeysReplaceTheFlowScales) {
  // The cellular case with [validity] keys: U, L given (T = L/U), the depth of the 2D box as
  // a volume ((2π × 0.1)² × 0.01 m³), a slip and a temperature.
  const std::vector<std::string> keys{"validity.velocity_scale=0.1", "validity.length_scale=0.05",
                                      "validity.domain_volume=0.003947841760435743",
                                      "validity.temperature=280", "validity.slip_velocity=0.05"};
  const auto reports =
      reports_of(io::CaseFile::load(source_dir() / "examples/cellular_flow/case.toml", keys));
  const validity::Report& r = reports[0];
  EXPECT_EQ(r.input.flow.velocity, 0.1);
  EXPECT_EQ(r.input.flow.length, 0.05);
  EXPECT_DOUBLE_EQ(r.input.flow.time, 0.5);
  EXPECT_EQ(r.input.flow.source, "flow cellular and [validity]");
  EXPECT_EQ(*r.input.fluid.temperature, 280.0);
  // Re_p = a W/ν = 3.9685e-4 × 0.05/1e-6 = 19.8425.
  EXPECT_NEAR(*r.criterion(validity::CriterionId::particle_reynolds).value, 19.8425, 1e-9);
  // α_p = 1e4 × (4/3)π (3.9685e-4)³/0.0039478 = 6.627e-4.
  const double alpha =
      1e4 * 4.0 / 3.0 * std::numbers::pi * std::pow(3.9685e-4, 3) / 0.003947841760435743;
  EXPECT_NEAR(*r.criterion(validity::CriterionId::solid_fraction).value, alpha, alpha * 1e-12);
}

TEST(CheckCommand, GasDetectedFromDensityWithKineticMeanFreePath) {
  // The Candelier case in air (ρ_f = 1.2 kg/m³ < 100: a gas): λ from p = 101325 Pa, R = 287.05,
  // θ = 293.15 K and μ = 1.2 × 1.5e-5: λ = (1.8e-5/101325) × 363.566 = 6.4587e-8 m.
  const std::vector<std::string> air{"fluid.density=1.2", "fluid.viscosity=1.5e-5",
                                     "time.step=1e-5", "time.end=1e-4"};
  const auto reports =
      reports_of(io::CaseFile::load(source_dir() / "examples/candelier/case.toml", air));
  const validity::Report& r = reports[0];
  EXPECT_TRUE(r.input.fluid.is_gas);
  ASSERT_TRUE(r.input.fluid.mean_free_path.has_value());
  EXPECT_NEAR(*r.input.fluid.mean_free_path, 1.8e-5 / 101325 * 363.56591, 1e-13);
  EXPECT_EQ(r.criterion(validity::CriterionId::knudsen).status, validity::Status::holds);
}

TEST(CheckCommand, JsonAndTextOutput) {
  CheckOptions options;
  options.case_file = (source_dir() / "examples/candelier/case.toml").string();
  options.format = "json";
  const std::string json = run_and_capture(options);
  EXPECT_EQ(json.rfind("{\"reports\":[{\"schema\":\"riley.validity/1\"", 0), 0u) << json;
  EXPECT_NE(json.find("\"force\":\"history\""), std::string::npos);
  options.format = "text";
  const std::string text = run_and_capture(options);
  EXPECT_NE(text.find("Applicability of the Maxey-Riley equation"), std::string::npos);
  EXPECT_NE(text.find("flow solid_body_rotation"), std::string::npos);
}

TEST(CheckCommand, BadInputIsAnInputError) {
  CheckOptions options;
  options.case_file = (source_dir() / "examples/candelier/case.toml").string();
  options.format = "yaml";
  EXPECT_THROW(run_check_command(options), core::InputError);
  options.format = "text";
  options.overrides = {"validity.velocty_scale=1"};  // misspelt: rejected like any unknown key
  EXPECT_THROW(run_check_command(options), core::InputError);
  options.overrides = {"validity.domain_volume=-1"};
  EXPECT_THROW(run_check_command(options), core::InputError);
  options.overrides = {"validity.fluid_phase=plasma"};
  EXPECT_THROW(run_check_command(options), core::InputError);
}

}  // namespace
}  // namespace riley::app
