#include "dem/dem_output.hpp"

#include <hdf5.h>

#include <fmt/format.h>

#include <cstdint>
#include <stdexcept>

#include "io/vtk_xml.hpp"

namespace riley::dem {

namespace {

// Closes an HDF5 handle at scope exit.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  }
  ~Handle() { close_(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// Objects without modification times: the same records give the same bytes (runs can be
// compared file by file).
hid_t untimed(hid_t property_class) {
  const hid_t properties = H5Pcreate(property_class);
  if (properties >= 0 && H5Pset_obj_track_times(properties, 0) < 0) {
    H5Pclose(properties);
    return -1;
  }
  return properties;
}

void write_dataset(hid_t group, const char* name, hid_t type, const void* data, hsize_t rows,
                   hsize_t columns) {
  const hsize_t dims[2] = {rows, columns};
  Handle space(H5Screate_simple(columns > 1 ? 2 : 1, dims, nullptr), H5Sclose,
               std::string("create the space of ") + name);
  const Handle properties(untimed(H5P_DATASET_CREATE), H5Pclose, "create untimed datasets");
  Handle set(H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, properties.get(), H5P_DEFAULT),
             H5Dclose, std::string("create ") + name);
  if (rows > 0 && H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    throw std::runtime_error(std::string("HDF5: cannot write ") + name);
  }
}

void write_attribute(hid_t object, const char* name, long long value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar space");
  Handle attribute(
      H5Acreate2(object, name, H5T_NATIVE_LLONG, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
      std::string("create attribute ") + name);
  H5Awrite(attribute.get(), H5T_NATIVE_LLONG, &value);
}

void write_text_attribute(hid_t object, const char* name, const std::string& text) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "copy the string type");
  H5Tset_size(type.get(), std::max<std::size_t>(1, text.size()));
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar space");
  Handle attribute(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                   H5Aclose, std::string("create attribute ") + name);
  H5Awrite(attribute.get(), type.get(), text.empty() ? " " : text.c_str());
}

std::filesystem::path temporary(const std::filesystem::path& file) {
  return file.string() + ".tmp";
}

void finish(const std::filesystem::path& file) {
  std::filesystem::rename(temporary(file), file);
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

std::vector<double> read_doubles(hid_t group, const char* name, std::size_t values) {
  std::vector<double> out(values);
  Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, std::string("open ") + name);
  if (values > 0) H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  return out;
}

std::vector<std::int64_t> read_integers(hid_t group, const char* name, std::size_t values) {
  std::vector<std::int64_t> out(values);
  Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, std::string("open ") + name);
  if (values > 0) H5Dread(set.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  return out;
}

}  // namespace

void write_impacts_hdf5(const std::filesystem::path& file, const std::vector<ImpactRecord>& impacts,
                        long analytic_particles, long lost_impacts,
                        const std::vector<std::string>& wall_names) {
  const auto n = static_cast<hsize_t>(impacts.size());
  std::vector<double> time, normal, tangential;
  std::vector<std::int64_t> particle, partner;
  std::vector<Vec3> position, contact;
  for (const ImpactRecord& r : impacts) {
    time.push_back(r.time);
    normal.push_back(r.normal_velocity);
    tangential.push_back(r.tangential_velocity);
    particle.push_back(r.particle_id);
    partner.push_back(r.partner_id);
    position.push_back(r.position);
    contact.push_back(r.contact_point);
  }
  {
    Handle h5(H5Fcreate(temporary(file).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
              "create " + temporary(file).string());
    const Handle group_properties(untimed(H5P_GROUP_CREATE), H5Pclose, "create untimed groups");
    Handle group(H5Gcreate2(h5.get(), "impacts", H5P_DEFAULT, group_properties.get(), H5P_DEFAULT),
                 H5Gclose, "create /impacts");
    write_dataset(group.get(), "time", H5T_NATIVE_DOUBLE, time.data(), n, 1);
    write_dataset(group.get(), "particle_id", H5T_NATIVE_INT64, particle.data(), n, 1);
    write_dataset(group.get(), "partner_id", H5T_NATIVE_INT64, partner.data(), n, 1);
    write_dataset(group.get(), "normal_velocity", H5T_NATIVE_DOUBLE, normal.data(), n, 1);
    write_dataset(group.get(), "tangential_velocity", H5T_NATIVE_DOUBLE, tangential.data(), n, 1);
    write_dataset(group.get(), "position", H5T_NATIVE_DOUBLE, flatten(position).data(), n, 3);
    write_dataset(group.get(), "contact_point", H5T_NATIVE_DOUBLE, flatten(contact).data(), n, 3);
    write_attribute(group.get(), "analytic_particles", analytic_particles);
    write_attribute(group.get(), "lost_impacts", lost_impacts);
    std::string walls;
    for (std::size_t w = 0; w < wall_names.size(); ++w) {
      walls += fmt::format("{} (partner_id {}): {}\n", w, -1 - static_cast<long>(w), wall_names[w]);
    }
    write_text_attribute(group.get(), "walls", walls);
  }
  finish(file);
}

std::vector<ImpactRecord> read_impacts_hdf5(const std::filesystem::path& file) {
  Handle h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + file.string());
  Handle group(H5Gopen2(h5.get(), "impacts", H5P_DEFAULT), H5Gclose, "open /impacts");
  hsize_t n = 0;
  {
    Handle set(H5Dopen2(group.get(), "time", H5P_DEFAULT), H5Dclose, "open time");
    Handle space(H5Dget_space(set.get()), H5Sclose, "get the space of time");
    H5Sget_simple_extent_dims(space.get(), &n, nullptr);
  }
  const auto count = static_cast<std::size_t>(n);
  const auto time = read_doubles(group.get(), "time", count);
  const auto normal = read_doubles(group.get(), "normal_velocity", count);
  const auto tangential = read_doubles(group.get(), "tangential_velocity", count);
  const auto position = read_doubles(group.get(), "position", 3 * count);
  const auto contact = read_doubles(group.get(), "contact_point", 3 * count);
  const auto particle = read_integers(group.get(), "particle_id", count);
  const auto partner = read_integers(group.get(), "partner_id", count);
  std::vector<ImpactRecord> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    out[i] = {time[i],
              particle[i],
              partner[i],
              normal[i],
              tangential[i],
              Vec3(position[3 * i], position[3 * i + 1], position[3 * i + 2]),
              Vec3(contact[3 * i], contact[3 * i + 1], contact[3 * i + 2])};
  }
  return out;
}

void write_fluxes_hdf5(const std::filesystem::path& file,
                       const std::vector<FluxSurface>& surfaces) {
  {
    Handle h5(H5Fcreate(temporary(file).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
              "create " + temporary(file).string());
    const Handle group_properties(untimed(H5P_GROUP_CREATE), H5Pclose, "create untimed groups");
    Handle root(H5Gcreate2(h5.get(), "fluxes", H5P_DEFAULT, group_properties.get(), H5P_DEFAULT),
                H5Gclose, "create /fluxes");
    for (const FluxSurface& f : surfaces) {
      Handle group(
          H5Gcreate2(root.get(), f.name.c_str(), H5P_DEFAULT, group_properties.get(), H5P_DEFAULT),
          H5Gclose, "create /fluxes/" + f.name);
      const auto n = static_cast<hsize_t>(f.records.size());
      std::vector<double> time;
      std::vector<std::int64_t> particle;
      std::vector<std::int8_t> direction;
      std::vector<Vec3> point, velocity;
      for (const FluxRecord& r : f.records) {
        time.push_back(r.time);
        particle.push_back(r.particle_id);
        direction.push_back(static_cast<std::int8_t>(r.direction));
        point.push_back(r.point);
        velocity.push_back(r.velocity);
      }
      write_dataset(group.get(), "time", H5T_NATIVE_DOUBLE, time.data(), n, 1);
      write_dataset(group.get(), "particle_id", H5T_NATIVE_INT64, particle.data(), n, 1);
      write_dataset(group.get(), "direction", H5T_NATIVE_INT8, direction.data(), n, 1);
      write_dataset(group.get(), "point", H5T_NATIVE_DOUBLE, flatten(point).data(), n, 3);
      write_dataset(group.get(), "velocity", H5T_NATIVE_DOUBLE, flatten(velocity).data(), n, 3);
      write_attribute(group.get(), "crossings_positive", f.crossings_positive);
      write_attribute(group.get(), "crossings_negative", f.crossings_negative);
    }
  }
  finish(file);
}

void write_wear_vtu(const std::filesystem::path& file, const TriangleSurface& surface,
                    const Placement& placement, const std::vector<double>& wear) {
  std::vector<double> points;
  for (const Vec3& v : surface.vertices()) {
    const Vec3 x = placement.to_world(v);
    points.insert(points.end(), {x.x(), x.y(), x.z()});
  }
  std::vector<int> triangles;
  for (std::size_t t = 0; t < surface.triangle_count(); ++t) {
    for (int k : surface.triangle(t)) triangles.push_back(k);
  }
  io::UnstructuredGrid grid =
      io::simplex_grid(std::move(points), std::span<const int>(triangles), 3);
  std::vector<double> values = wear;
  values.resize(surface.vertex_count(), 0.0);
  grid.point_data.push_back({"impact_wear", 1, std::move(values)});
  io::write_vtu(file, grid);
}

}  // namespace riley::dem
