#include "recovery/test_fields.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace riley::recovery {
namespace {

constexpr double pi = std::numbers::pi;

constexpr std::array<TestFieldInfo, 2> table = {{
    {TestField::sines, "sines", 2.0},
    {TestField::ethier_steinman, "ethier", 4.0},
}};

// Thesis Eq. (4.95), ω = π/2.
TestFieldSample sines(const Vec3& x) {
  constexpr double w = pi / 2;
  const double sx = std::sin(w * x[0]), sy = std::sin(w * x[1]), sz = std::sin(w * x[2]);
  const double cx = std::cos(w * x[0]), cy = std::cos(w * x[1]), cz = std::cos(w * x[2]);
  TestFieldSample s;
  s.velocity = Vec3(sx * sy * sz, 0, 0);
  s.gradient = Mat3::Zero();
  s.gradient.row(0) = Eigen::RowVector3d(w * cx * sy * sz, w * sx * cy * sz, w * sx * sy * cz);
  s.laplacian = Vec3(-3 * w * w * s.velocity[0], 0, 0);
  s.convective = s.gradient * s.velocity;
  return s;
}

// Ethier & Steinman (1994), t = 0, a = π/4, d = π/2.
TestFieldSample ethier_steinman(const Vec3& x) {
  constexpr double a = pi / 4;
  constexpr double d = pi / 2;
  TestFieldSample s;
  s.gradient = Mat3::Zero();
  for (int i = 0; i < 3; ++i) {
    const int p = i, q = (i + 1) % 3, r = (i + 2) % 3;
    const double ep = std::exp(a * x[p]), er = std::exp(a * x[r]);
    const double phase1 = a * x[q] + d * x[r];  // A = e^{a x_p} sin(a x_q + d x_r)
    const double phase2 = a * x[p] + d * x[q];  // B = e^{a x_r} cos(a x_p + d x_q)
    const double A = ep * std::sin(phase1), Ac = ep * std::cos(phase1);
    const double B = er * std::cos(phase2), Bs = er * std::sin(phase2);
    s.velocity[i] = -a * (A + B);
    // ∂A: (a A, a Ac, d Ac) along (p, q, r); ∂B: (−a Bs, −d Bs, a B).
    s.gradient(i, p) = -a * (a * A - a * Bs);
    s.gradient(i, q) = -a * (a * Ac - d * Bs);
    s.gradient(i, r) = -a * (d * Ac + a * B);
  }
  s.laplacian = -d * d * s.velocity;  // Beltrami: Δ(e^{a x} sin(a y + d z)) = (a² − a² − d²)(...)
  s.convective = s.gradient * s.velocity;
  return s;
}

}  // namespace

std::span<const TestFieldInfo> test_fields() {
  return table;
}

TestField parse_test_field(std::string_view name, std::string_view where) {
  std::string known;
  for (const TestFieldInfo& info : table) {
    if (info.name == name) return info.field;
    known += (known.empty() ? "\"" : ", \"") + std::string(info.name) + "\"";
  }
  throw core::InputError(std::string(where), "unknown field \"" + std::string(name) +
                                                 "\" (expected one of " + known + ")");
}

std::string_view to_string(TestField field) {
  for (const TestFieldInfo& info : table) {
    if (info.field == field) return info.name;
  }
  return "unknown";
}

double length_scale(TestField field) {
  for (const TestFieldInfo& info : table) {
    if (info.field == field) return info.length_scale;
  }
  return 1.0;
}

TestFieldSample evaluate(TestField field, const Vec3& x) {
  return field == TestField::sines ? sines(x) : ethier_steinman(x);
}

NodalTestField evaluate_at_nodes(TestField field, std::span<const double> coordinates) {
  const auto n = static_cast<std::ptrdiff_t>(coordinates.size() / 3);
  NodalTestField f;
  f.velocity.resize(3 * n);
  f.gradient.resize(9 * n);
  f.laplacian.resize(3 * n);
  f.convective.resize(3 * n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const TestFieldSample s =
        evaluate(field, Vec3(coordinates[3 * k], coordinates[3 * k + 1], coordinates[3 * k + 2]));
    for (int i = 0; i < 3; ++i) {
      f.velocity[3 * k + i] = s.velocity[i];
      f.laplacian[3 * k + i] = s.laplacian[i];
      f.convective[3 * k + i] = s.convective[i];
      for (int j = 0; j < 3; ++j) f.gradient[9 * k + 3 * i + j] = s.gradient(i, j);
    }
  }
  return f;
}

}  // namespace riley::recovery
