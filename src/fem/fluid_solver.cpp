#include "fem/fluid_solver.hpp"
#include "fem/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/timer.hpp"
#include "fem/fluid_solver_impl.hpp"
#include "fem/quadrature.hpp"

namespace riley::fem {

std::string boundary_type_choices() {
  constexpr BoundaryType kTypes[] = {BoundaryType::no_slip, BoundaryType::velocity,
                                     BoundaryType::outflow, BoundaryType::traction,
                                     BoundaryType::slip,    BoundaryType::do_nothing};
  std::string list;
  const std::size_t count = std::size(kTypes);
  for (std::size_t k = 0; k < count; ++k) {
    list += k == 0 ? "" : (k + 1 == count ? " or " : ", ");
    list += fmt::format("\"{}\"", to_string(kTypes[k]));
  }
  return list;
}

VectorExpression constant_vector(double x, double y, double z) {
  return {Expression::constant(x), Expression::constant(y), Expression::constant(z)};
}

namespace {

std::string format_history(const std::vector<double>& residuals) {
  std::string text;
  for (std::size_t i = 0; i < residuals.size(); ++i) {
    text += fmt::format("{}{:.3e}", i ? ", " : "", residuals[i]);
  }
  return text;
}

}  // namespace

FluidSolver::Impl::Impl(const mesh::Mesh& m, FluidSettings s, std::vector<BoundaryCondition> c)
    : mesh(m),
      settings(std::move(s)),
      conditions(std::move(c)),
      dim(m.dimension),
      block(m.dimension + 1),
      pattern(m.node_neighbours, m.dimension + 1),
      positions(pattern, m.elements, m.dimension + 1),
      matrix(pattern) {
  if (dim != 2 && dim != 3) throw std::invalid_argument("FluidSolver: dimension must be 2 or 3");
  const std::size_t nodes = static_cast<std::size_t>(mesh.node_count());
  const std::size_t elements = static_cast<std::size_t>(mesh.element_count());
  const std::size_t dofs = nodes * block;
  unknowns.assign(dofs, 0.0);
  acceleration.assign(nodes * dim, 0.0);
  history.assign(nodes * dim, 0.0);
  body_force.assign(nodes * dim, 0.0);
  rhs.assign(dofs, 0.0);
  residual.assign(dofs, 0.0);
  reactions.assign(dofs, 0.0);
  increment.assign(dofs, 0.0);
  fluid_fraction.assign(nodes, 1.0);
  fluid_fraction_rate.assign(elements, 0.0);
  element_viscosity.assign(elements, settings.rheology.viscosity);
  if (settings.stabilization == Stabilization::oss) {
    projections.assign(dofs, 0.0);
    projection_load.assign(dofs, 0.0);
  }
  if (settings.stabilization == Stabilization::asgs &&
      settings.viscous_residual == ViscousResidual::projected_stress) {
    stress_projection.assign(nodes * dim * dim, 0.0);
    stress_load.assign(nodes * dim * dim, 0.0);
    viscous_divergence.assign(elements * dim, 0.0);
  }
  if (!projections.empty() || !viscous_divergence.empty()) {
    projector = std::make_unique<L2Projection>(mesh, settings.oss_projection);
  }
  if (settings.dynamic_subscales && !settings.steady) {
    const std::size_t per_element =
        (dim == 2 ? degree2_rule<2>().size() : degree2_rule<3>().size()) * dim;
    subscales.assign(elements * per_element, 0.0);
    old_subscales.assign(elements * per_element, 0.0);
  }
  for (int i = 0; i < 3; ++i) {
    body_force_depends_on_time =
        body_force_depends_on_time || settings.body_force[i].depends_on_time();
  }
  build_constraints();
  compute_lumped_mass();
  solver = std::make_unique<LinearSolver>(pattern, settings.petsc_options.empty()
                                                       ? std::string(kDefaultFluidSolverOptions)
                                                       : settings.petsc_options);
  solver->set_matrix(matrix);
  solver->set_constant_pressure_null_space(pressure_null_space);
  if (settings.anderson_depth > 0) {
    anderson = std::make_unique<AndersonAccelerator>(dofs, settings.anderson_depth);
  }
}

void FluidSolver::Impl::refresh_partition() {
  const int threads = assembly_threads(mesh.element_count());
  if (partition.threads() != threads) partition = ElementPartition(mesh, threads);
}

void FluidSolver::Impl::evaluate_body_force(double t) {
  const Index nodes = mesh.node_count();
#pragma omp parallel for schedule(static) if (static_cast <std::size_t>(nodes) >= kParallelElements)
  for (Index node = 0; node < nodes; ++node) {
    const Vec3 x = mesh.node(node);
    for (int i = 0; i < dim; ++i) {
      body_force[static_cast<std::size_t>(node) * dim + i] =
          settings.body_force[i].evaluate(x.x(), x.y(), x.z(), t);
    }
  }
  add_momentum_source();
  update_reaction();
}

// f^a += s^a/(α_f^a ρ_f): the particles' force per unit mass of fluid, thesis Eq. (4.127)
// divided by α_f ρ_f (Eq. (4.131) with f = g − f_fp/(α_f ρ_f), s = −f_fp). Nodal, so the
// element loops see one body force and a run without a source pays nothing.
void FluidSolver::Impl::add_momentum_source() {
  if (momentum_source.empty()) return;
  const std::size_t nodes = static_cast<std::size_t>(mesh.node_count());
  const double density = settings.rheology.density;
  for (std::size_t node = 0; node < nodes; ++node) {
    const double fluid_mass = fluid_fraction[node] * density;  // α_f ρ_f (kg/m³)
    for (int i = 0; i < dim; ++i) {
      body_force[node * dim + i] += momentum_source[node * dim + i] / fluid_mass;
    }
  }
}

// σ^a = K^a/(α_f^a ρ_f), the reaction rate of τ₁ (stabilization.hpp), from the particles' drag
// coefficient and the α_f of this solve; none without a drag coefficient.
void FluidSolver::Impl::update_reaction() {
  if (drag_coefficient.empty()) {
    reaction.clear();
    return;
  }
  const double density = settings.rheology.density;
  reaction.resize(drag_coefficient.size());
  for (std::size_t node = 0; node < reaction.size(); ++node) {
    reaction[node] = drag_coefficient[node] / (fluid_fraction[node] * density);
  }
}

double FluidSolver::Impl::free_residual_norm() const {
  double sum = 0.0;
  const std::size_t size = residual.size();
#pragma omp parallel for schedule(static) reduction(+ : sum) if (size >= kParallelEntries)
  for (std::size_t k = 0; k < size; ++k) sum += residual[k] * residual[k];
  return std::sqrt(sum);
}

PicardReport FluidSolver::Impl::picard(const BossakCoefficients& coefficients, bool steady,
                                       double t) {
  PicardReport report;
  evaluate_body_force(t);
  set_dirichlet_values(t);
  const double tolerance = settings.picard_tolerance;
  const std::size_t nodes = static_cast<std::size_t>(mesh.node_count());
  double reference = 0.0;
  bool increment_small = false;
  if (anderson) anderson->reset();
  std::vector<double> previous;
  for (int assembly = 0;; ++assembly) {
    core::WallTimer timer;
    update_viscosities();
    update_projections();
    update_viscous_divergence();
    assemble(coefficients, steady);
    add_traction_loads(t);
    matrix.multiply(unknowns, residual);
    for (std::size_t k = 0; k < residual.size(); ++k) residual[k] = rhs[k] - residual[k];
    reactions = residual;
    apply_constraints();
    const double norm = free_residual_norm();
    report.assembly_seconds += timer.seconds();
    report.residuals.push_back(norm);
    if (!std::isfinite(norm)) {
      throw core::SolverError(
          fmt::format("fluid: the nonlinear residual is not finite at t = {} "
                      "(Picard residuals: {})",
                      t, format_history(report.residuals)));
    }
    if (assembly == 0) reference = norm;
    if (norm <= tolerance * reference || norm == 0.0 || increment_small) {
      report.converged = true;
      break;
    }
    if (norm > settings.divergence_factor * reference) {
      throw core::SolverError(
          fmt::format("fluid: Picard iterations diverge at t = {} (residuals: {})", t,
                      format_history(report.residuals)));
    }
    if (report.iterations >= settings.max_picard_iterations) break;

    solver->matrix_changed();
    const LinearSolveReport linear = solver->solve(residual, increment);
    report.iterations += 1;
    report.linear_iterations += linear.iterations;
    report.setup_seconds += linear.setup_seconds;
    report.solve_seconds += linear.solve_seconds;
    report.linear_reason = linear.reason;
    if (!linear.converged && linear.reason != "DIVERGED_ITS") {
      throw core::SolverError(
          fmt::format("fluid: the linear solver failed at t = {} ({} after {} iterations; Picard "
                      "residuals: {})",
                      t, linear.reason, linear.iterations, format_history(report.residuals)));
    }
    if (!linear.converged) {
      core::warn(
          "fluid: linear solver stopped at its iteration limit ({} iterations, residual "
          "{:.3e} of {:.3e}) at t = {}",
          linear.iterations, linear.final_residual, linear.initial_residual, t);
    }
    if (anderson) {
      previous = unknowns;
      anderson->update(unknowns, increment);
      for (std::size_t k = 0; k < increment.size(); ++k) increment[k] = unknowns[k] - previous[k];
    } else {
      for (std::size_t k = 0; k < increment.size(); ++k) unknowns[k] += increment[k];
    }
    double increment_norm = 0.0, velocity_norm = 0.0;
    for (std::size_t node = 0; node < nodes; ++node) {
      for (int i = 0; i < dim; ++i) {
        const std::size_t k = node * block + i;
        increment_norm += increment[k] * increment[k];
        velocity_norm += unknowns[k] * unknowns[k];
      }
    }
    increment_small = std::sqrt(increment_norm) <= tolerance * std::sqrt(velocity_norm);
    if (pressure_null_space) {
      // The pressure is defined up to a constant: keep its mean zero.
      double weighted = 0.0, total = 0.0;
      for (std::size_t node = 0; node < nodes; ++node) {
        weighted += lumped_mass[node] * unknowns[node * block + dim];
        total += lumped_mass[node];
      }
      const double mean = weighted / total;
      for (std::size_t node = 0; node < nodes; ++node) unknowns[node * block + dim] -= mean;
    }
  }
  if (!report.converged) {
    const std::string message = fmt::format(
        "fluid: Picard iterations did not converge in {} iterations at t = {} (residuals: {})",
        report.iterations, t, format_history(report.residuals));
    if (settings.fail_if_not_converged) throw core::SolverError(message);
    core::warn("{}", message);
  }
  return report;
}

// ---- FluidSolver ---------------------------------------------------------------------------

FluidSolver::FluidSolver(const mesh::Mesh& mesh, FluidSettings settings,
                         std::vector<BoundaryCondition> boundary_conditions)
    : impl_(std::make_unique<Impl>(mesh, std::move(settings), std::move(boundary_conditions))) {}

FluidSolver::~FluidSolver() = default;

int FluidSolver::dimension() const {
  return impl_->dim;
}
const mesh::Mesh& FluidSolver::mesh() const {
  return impl_->mesh;
}
const FluidSettings& FluidSolver::settings() const {
  return impl_->settings;
}
double FluidSolver::time() const {
  return impl_->time;
}
void FluidSolver::set_time(double t) {
  impl_->time = t;
}
std::size_t FluidSolver::unknown_count() const {
  return impl_->unknowns.size();
}

void FluidSolver::set_initial_velocity(const VectorExpression& velocity) {
  Impl& s = *impl_;
  for (Index node = 0; node < s.mesh.node_count(); ++node) {
    const Vec3 x = s.mesh.node(node);
    for (int i = 0; i < s.dim; ++i) {
      s.unknowns[static_cast<std::size_t>(node) * s.block + i] =
          velocity[i].evaluate(x.x(), x.y(), x.z(), s.time);
    }
  }
}

void FluidSolver::set_initial_pressure(const Expression& pressure) {
  Impl& s = *impl_;
  for (Index node = 0; node < s.mesh.node_count(); ++node) {
    const Vec3 x = s.mesh.node(node);
    s.unknowns[static_cast<std::size_t>(node) * s.block + s.dim] =
        pressure.evaluate(x.x(), x.y(), x.z(), s.time) / s.settings.rheology.density;
  }
}

void FluidSolver::set_initial_acceleration(const VectorExpression& acceleration) {
  Impl& s = *impl_;
  for (Index node = 0; node < s.mesh.node_count(); ++node) {
    const Vec3 x = s.mesh.node(node);
    for (int i = 0; i < s.dim; ++i) {
      s.acceleration[static_cast<std::size_t>(node) * s.dim + i] =
          acceleration[i].evaluate(x.x(), x.y(), x.z(), s.time);
    }
  }
  s.have_acceleration = true;
}

void FluidSolver::set_initial_state(std::span<const double> velocity,
                                    std::span<const double> pressure,
                                    std::span<const double> acceleration) {
  Impl& s = *impl_;
  const auto nodes = static_cast<std::size_t>(s.mesh.node_count());
  if (velocity.size() != 3 * nodes || (!pressure.empty() && pressure.size() != nodes) ||
      (!acceleration.empty() && acceleration.size() != 3 * nodes)) {
    throw std::invalid_argument("FluidSolver::set_initial_state: wrong sizes");
  }
  for (std::size_t node = 0; node < nodes; ++node) {
    for (int i = 0; i < s.dim; ++i) {
      s.unknowns[node * s.block + i] = velocity[3 * node + i];
      if (!acceleration.empty()) s.acceleration[node * s.dim + i] = acceleration[3 * node + i];
    }
    if (!pressure.empty()) {
      s.unknowns[node * s.block + s.dim] = pressure[node] / s.settings.rheology.density;
    }
  }
  if (!acceleration.empty()) s.have_acceleration = true;
}

void FluidSolver::set_fluid_fraction(std::span<const double> nodal_fraction,
                                     std::span<const double> element_rate) {
  Impl& s = *impl_;
  if (nodal_fraction.size() != s.fluid_fraction.size() ||
      element_rate.size() != s.fluid_fraction_rate.size()) {
    throw std::invalid_argument("FluidSolver::set_fluid_fraction: wrong sizes");
  }
  std::copy(nodal_fraction.begin(), nodal_fraction.end(), s.fluid_fraction.begin());
  std::copy(element_rate.begin(), element_rate.end(), s.fluid_fraction_rate.begin());
}

std::span<const double> FluidSolver::fluid_fraction() const { return impl_->fluid_fraction; }

void FluidSolver::set_momentum_source(std::span<const double> nodal_force_density) {
  Impl& s = *impl_;
  if (nodal_force_density.empty()) {
    s.momentum_source.clear();
    return;
  }
  if (nodal_force_density.size() != s.body_force.size()) {
    throw std::invalid_argument(
        "FluidSolver::set_momentum_source: expected dimension() values per node");
  }
  s.momentum_source.assign(nodal_force_density.begin(), nodal_force_density.end());
}

void FluidSolver::set_drag_coefficient(std::span<const double> nodal_coefficient,
                                       DragExchange exchange) {
  Impl& s = *impl_;
  s.implicit_drag = false;
  s.drag_reference.clear();
  if (nodal_coefficient.empty()) {
    s.drag_coefficient.clear();
    return;
  }
  if (nodal_coefficient.size() != s.fluid_fraction.size()) {
    throw std::invalid_argument("FluidSolver::set_drag_coefficient: expected one value per node");
  }
  s.drag_coefficient.assign(nodal_coefficient.begin(), nodal_coefficient.end());
  if (exchange == DragExchange::semi_implicit) {
    // u*: the velocity now, the one the particles' drag was computed with.
    const std::size_t nodes = s.fluid_fraction.size();
    s.drag_reference.resize(nodes * s.dim);
    for (std::size_t node = 0; node < nodes; ++node) {
      for (int i = 0; i < s.dim; ++i) {
        s.drag_reference[node * s.dim + i] = s.unknowns[node * s.block + i];
      }
    }
    s.implicit_drag = true;
  }
}

PicardReport FluidSolver::solve_steady() {
  Impl& s = *impl_;
  const std::vector<double> saved = s.unknowns;
  try {
    std::fill(s.history.begin(), s.history.end(), 0.0);
    return s.picard(BossakCoefficients{}, true, s.time);
  } catch (...) {
    s.unknowns = saved;
    throw;
  }
}

PicardReport FluidSolver::advance(double dt) {
  Impl& s = *impl_;
  if (!(dt > 0.0)) throw std::invalid_argument("FluidSolver::advance: dt must be > 0");
  if (s.settings.steady) {
    s.time += dt;
    try {
      return solve_steady();
    } catch (...) {
      s.time -= dt;
      throw;
    }
  }
  const bool bossak = s.have_acceleration || s.settings.start_with_bossak;
  const BossakCoefficients c(bossak ? s.settings.bossak : BossakParameters::backward_euler(), dt);
  const std::size_t nodes = static_cast<std::size_t>(s.mesh.node_count());
  const std::vector<double> old_unknowns = s.unknowns;
  for (std::size_t node = 0; node < nodes; ++node) {
    for (int i = 0; i < s.dim; ++i) {
      s.history[node * s.dim + i] =
          c.history(old_unknowns[node * s.block + i], s.acceleration[node * s.dim + i]);
    }
  }
  if (s.settings.predictor == Predictor::constant_acceleration && s.have_acceleration) {
    // First iterate u^n + Δt u̇^n: (4.57) with u̇^{n+1} = u̇^n. It only moves the start of the
    // Picard iterations (the Dirichlet values are set in picard()); the pressure starts at p^n.
    for (std::size_t node = 0; node < nodes; ++node) {
      for (int i = 0; i < s.dim; ++i) {
        s.unknowns[node * s.block + i] += dt * s.acceleration[node * s.dim + i];
      }
    }
  }
  if (!s.subscales.empty()) s.old_subscales = s.subscales;
  PicardReport report;
  try {
    report = s.picard(c, false, s.time + dt);
  } catch (...) {
    s.unknowns = old_unknowns;
    throw;
  }
  for (std::size_t node = 0; node < nodes; ++node) {
    for (int i = 0; i < s.dim; ++i) {
      double& udot = s.acceleration[node * s.dim + i];
      udot = c.new_acceleration(s.unknowns[node * s.block + i], old_unknowns[node * s.block + i],
                                udot);
    }
  }
  s.update_subscales(c);
  s.time += dt;
  s.have_acceleration = true;
  return report;
}

Vec3 FluidSolver::velocity(mesh::Index node) const {
  Vec3 v = Vec3::Zero();
  for (int i = 0; i < impl_->dim; ++i) {
    v[i] = impl_->unknowns[static_cast<std::size_t>(node) * impl_->block + i];
  }
  return v;
}

double FluidSolver::pressure(mesh::Index node) const {
  return impl_->settings.rheology.density *
         impl_->unknowns[static_cast<std::size_t>(node) * impl_->block + impl_->dim];
}

bool FluidSolver::has_acceleration() const {
  return impl_->have_acceleration;
}

Vec3 FluidSolver::acceleration(mesh::Index node) const {
  Vec3 a = Vec3::Zero();
  for (int i = 0; i < impl_->dim; ++i) {
    a[i] = impl_->acceleration[static_cast<std::size_t>(node) * impl_->dim + i];
  }
  return a;
}

std::span<const double> FluidSolver::unknowns() const {
  return impl_->unknowns;
}
std::span<const double> FluidSolver::element_viscosities() const {
  return impl_->element_viscosity;
}

Vec3 FluidSolver::boundary_force(std::string_view boundary) const {
  const Impl& s = *impl_;
  Vec3 force = Vec3::Zero();
  for (const Index node : s.mesh.boundary_nodes(boundary)) {
    for (int i = 0; i < s.dim; ++i) {
      force[i] += s.reactions[static_cast<std::size_t>(node) * s.block + i];
    }
  }
  return s.settings.rheology.density * force;
}

void FluidSolver::assemble_system(double dt) {
  Impl& s = *impl_;
  const bool steady = !(dt > 0.0);
  const BossakCoefficients c =
      steady ? BossakCoefficients{} : BossakCoefficients(s.settings.bossak, dt);
  s.update_viscosities();
  s.update_projections();
  s.update_viscous_divergence();
  s.assemble(c, steady);
}

std::string FluidSolver::linear_solver_description() const {
  return impl_->solver->describe();
}

std::size_t FluidSolver::memory_bytes() const {
  const Impl& s = *impl_;
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t total =
      bytes(s.matrix.values()) + bytes(s.pattern.row_offsets()) + bytes(s.pattern.columns());
  total += bytes(s.unknowns) + bytes(s.acceleration) + bytes(s.subscales) + bytes(s.old_subscales) +
           bytes(s.fluid_fraction) + bytes(s.fluid_fraction_rate) + bytes(s.element_viscosity) +
           bytes(s.projections) + bytes(s.projection_load) + bytes(s.stress_projection) +
           bytes(s.stress_load) + bytes(s.viscous_divergence) + bytes(s.lumped_mass) +
           bytes(s.history) + bytes(s.body_force) + bytes(s.momentum_source) + bytes(s.rhs) +
           bytes(s.residual) + bytes(s.reactions) + bytes(s.increment) + bytes(s.constrained);
  if (s.anderson) total += s.anderson->memory_bytes();
  total += s.solver->matrix_copy_bytes();
  total += static_cast<std::size_t>(s.partition.duplication() *
                                    static_cast<double>(s.mesh.element_count())) *
           sizeof(Index);
  total += static_cast<std::size_t>(s.mesh.element_count()) * (s.dim + 1) * (s.dim + 1) *
           sizeof(Index);  // element positions
  return total;
}

}  // namespace riley::fem
