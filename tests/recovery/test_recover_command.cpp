// `riley recover`: the VTU it writes holds the recovered fields, and bad input is rejected
// before any work with an InputError naming the option.
#include <gtest/gtest.h>

#include <cmath>

#include "app/recover_command.hpp"
#include "core/error.hpp"
#include "io/vtk_xml.hpp"
#include "recovery/test_fields.hpp"
#include "recovery_test_support.hpp"

using namespace riley;

namespace {

std::filesystem::path cube_msh() {
  const auto msh = recovery::support::scratch_directory() / "cube_L4_n6.msh";
  if (!std::filesystem::exists(msh))
    recovery::support::study_mesh(recovery::MeshFamily::irregular, 6);
  return msh;
}

const io::DataArray& array(const io::VtkFileContents& vtu, const std::string& name) {
  for (const io::DataArray& a : vtu.point_data) {
    if (a.name == name) return a;
  }
  throw std::runtime_error("no array " + name);
}

}  // namespace

TEST(RecoverCommand, WritesTheRecoveredFields) {
  app::RecoverOptions options;
  options.mesh_file = cube_msh().string();
  options.field = "ethier";
  options.method = "ppr";
  options.output = (recovery::support::scratch_directory() / "recovered.vtu").string();
  options.quiet = true;
  ASSERT_EQ(app::run_recover_command(options), 0);
  const io::VtkFileContents vtu = io::read_vtk_xml(options.output);
  EXPECT_EQ(vtu.type, "UnstructuredGrid");
  const std::pair<const char*, int> expected[] = {{"velocity", 3},
                                                  {"velocity_gradient", 9},
                                                  {"convective_term", 3},
                                                  {"velocity_laplacian", 3},
                                                  {"vorticity", 3}};
  for (const auto& [name, components] : expected) {
    EXPECT_EQ(array(vtu, name).components, components) << name;
    EXPECT_EQ(array(vtu, name).tuple_count(), vtu.point_count) << name;
  }
  // Values: the velocity is the field itself; the recovered gradient is close to the exact one
  // (ppr on this coarse mesh, h ≈ 0.8: relative E₂ of the gradient ≈ 0.1, so 0.5 is a loose bound
  // that still catches a wrong layout or a transposed gradient).
  const auto& u = std::get<std::vector<double>>(array(vtu, "velocity").values);
  const auto& g = std::get<std::vector<double>>(array(vtu, "velocity_gradient").values);
  double error2 = 0.0, norm2 = 0.0;
  for (std::size_t a = 0; a < vtu.point_count; ++a) {
    const Vec3 x(vtu.points[3 * a], vtu.points[3 * a + 1], vtu.points[3 * a + 2]);
    const recovery::TestFieldSample s = recovery::evaluate(recovery::TestField::ethier_steinman, x);
    for (int i = 0; i < 3; ++i) {
      ASSERT_DOUBLE_EQ(u[3 * a + i], s.velocity[i]);
      for (int j = 0; j < 3; ++j) {
        error2 += std::pow(g[9 * a + 3 * i + j] - s.gradient(i, j), 2);
        norm2 += std::pow(s.gradient(i, j), 2);
      }
    }
  }
  EXPECT_LT(std::sqrt(error2 / norm2), 0.5);
}

TEST(RecoverCommand, BadInputIsRejected) {
  app::RecoverOptions options;
  options.mesh_file = cube_msh().string();
  options.output = (recovery::support::scratch_directory() / "bad.vtu").string();
  options.quiet = true;
  auto where = [&](app::RecoverOptions o) {
    try {
      app::run_recover_command(o);
    } catch (const core::InputError& e) {
      return e.where();
    }
    return std::string("no error");
  };
  app::RecoverOptions field = options;
  field.field = "poiseuille";
  EXPECT_EQ(where(field), "--field");
  app::RecoverOptions method = options;
  method.method = "spr";
  EXPECT_EQ(where(method), "--method");
  app::RecoverOptions output = options;
  output.output = "out.vtk";
  EXPECT_EQ(where(output), "--output");
  app::RecoverOptions missing = options;
  missing.mesh_file = "/nonexistent/mesh.msh";
  EXPECT_EQ(where(missing), "/nonexistent/mesh.msh");
}
