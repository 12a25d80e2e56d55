#include "sim/outputs/tracking_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace riley::sim {

namespace {

std::string_view status_name(particles::ParticleStatus s) {
  switch (s) {
    case particles::ParticleStatus::active:
    case particles::ParticleStatus::outside:
      return "inside";
    case particles::ParticleStatus::exited:
      return "exited";
    case particles::ParticleStatus::deposited:
      return "deposited";
    case particles::ParticleStatus::lost:
      return "lost";
  }
  return "?";
}

std::string fates_header(const coupling::MeshBoundaries& b) {
  std::string h = "t,injected,inside,lost";
  for (const auto& s : b.specs()) h += ",exited:" + s.name;
  for (const auto& s : b.specs()) h += ",deposited:" + s.name;
  return h;
}

}  // namespace

std::string fates_summary(const coupling::FateCounts& counts) {
  return fmt::format("{} particles injected: {} inside, {} exited, {} deposited, {} lost",
                     counts.injected, counts.inside, counts.total_exited(),
                     counts.total_deposited(), counts.lost);
}

TrackingOutputs::TrackingOutputs(const std::filesystem::path& directory,
                                 const TrackingOutputSettings& settings,
                                 TrackedParticles& particles)
    : directory_(directory),
      settings_(settings),
      tracker_(particles.tracker()),
      fates_(directory / "fates.csv", fates_header(particles.tracker().boundaries())) {
  if (settings_.vtp_every > 0) vtp_.emplace(directory);
  particles.on_substep([this](const particles::MreIntegrator& m) {
    const long step = m.step_count();
    if (settings_.counts_every > 0 && step % settings_.counts_every == 0) write_counts();
    if (settings_.vtp_every > 0 && step % settings_.vtp_every == 0) write_vtp();
  });
}

void TrackingOutputs::start(const StepState&) {
  write_counts();
  if (vtp_) write_vtp();
}

void TrackingOutputs::step(const StepState& state) {
  if (!state.last) return;
  const long step = tracker_.integrator().step_count();
  if (counts_step_ != step) write_counts();
  if (vtp_ && vtp_step_ != step) write_vtp();
}

void TrackingOutputs::finish(const StepState&) {
  write_particles();
}

void TrackingOutputs::fail(const StepState&) {
  write_particles();
}

void TrackingOutputs::write_counts() {
  const coupling::FateCounts c = tracker_.counts();
  fates_.field(tracker_.time());
  fates_.field(static_cast<long long>(c.injected));
  fates_.field(static_cast<long long>(c.inside));
  fates_.field(static_cast<long long>(c.lost));
  for (std::size_t n : c.exited) fates_.field(static_cast<long long>(n));
  for (std::size_t n : c.deposited) fates_.field(static_cast<long long>(n));
  fates_.end_row();
  fates_.commit();
  counts_step_ = tracker_.integrator().step_count();
}

void TrackingOutputs::write_vtp() {
  const particles::MreIntegrator& m = tracker_.integrator();
  vtp_->write(m.particles(), m.active_count(), ParticleSelection::moving, m.time(), m.step_count());
  vtp_step_ = m.step_count();
}

void TrackingOutputs::write_particles() {
  // Written whole to a temporary file and renamed: a reader never sees half of it.
  const std::filesystem::path file = directory_ / "particles.csv";
  const std::filesystem::path partial = directory_ / "particles.csv.tmp";
  {
    io::CsvSeries out(partial, "id,status,boundary,t,x,y,z,vx,vy,vz,radius,x0,y0,z0");
    write_particle_rows(out);
  }
  std::filesystem::rename(partial, file);
}

void TrackingOutputs::write_particle_rows(io::CsvSeries& out) const {
  const coupling::ParticleTracker& t = tracker_;
  const particles::ParticleStore& s = t.integrator().particles();
  std::map<std::size_t, const coupling::FateRecord*> record_of;
  for (const coupling::FateRecord& r : t.fates().records()) record_of[r.index] = &r;
  // Release points in store order: the integrator sorts the releases by time (stably).
  std::vector<particles::Release> releases = t.releases();
  std::stable_sort(releases.begin(), releases.end(),
                   [](const auto& a, const auto& b) { return a.time < b.time; });
  std::vector<Vec3> start;
  for (const particles::Release& r : releases) {
    for (const Vec3& x : r.positions) start.push_back(x);
  }
  for (std::size_t p = 0; p < t.integrator().active_count(); ++p) {
    const auto it = record_of.find(p);
    const coupling::FateRecord* r = it == record_of.end() ? nullptr : it->second;
    out.field(static_cast<long long>(s.id[p]));
    out.field(status_name(s.status_of(p)));
    const int b = t.fates().boundary_of(p);
    out.field(b >= 0 ? std::string_view(t.boundaries().specs()[static_cast<std::size_t>(b)].name)
                     : std::string_view(""));
    out.field(r != nullptr ? r->time : t.time());
    const Vec3 x = r != nullptr ? r->position : Vec3(s.x[p], s.y[p], s.z[p]);
    const Vec3 v = r != nullptr ? r->velocity : Vec3(s.vx[p], s.vy[p], s.vz[p]);
    for (int d = 0; d < 3; ++d) out.field(x[d]);
    for (int d = 0; d < 3; ++d) out.field(v[d]);
    out.field(s.radius[p]);
    const Vec3 x0 = p < start.size() ? start[p] : Vec3::Constant(std::nan(""));
    for (int d = 0; d < 3; ++d) out.field(x0[d]);
    out.end_row();
  }
  out.commit();
}

}  // namespace riley::sim
