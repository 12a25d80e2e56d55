#pragma once
// ParaView files without a VTK dependency: VTK XML PolyData (.vtp) for particles, UnstructuredGrid
// (.vtu) for meshes and fields, and the .pvd collection that indexes a time series.
// Data are written as raw appended binary (little endian, UInt64 headers); every file is written
// atomically. A reader for the files we write is included, for tests and tools.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace riley::io {

// One named data array: `components` values per point (or cell), stored point after point.
struct DataArray {
  std::string name;
  int components = 1;
  std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::uint8_t>> values;

  std::size_t tuple_count() const;
};

// A point cloud: one vertex per point. `points` holds x, y, z of each point.
struct PolyData {
  std::vector<double> points;
  std::vector<DataArray> point_data;
};

// VTK cell type codes used by Riley.
enum class CellType : std::uint8_t { triangle = 5, tetrahedron = 10, line = 3, vertex = 1 };

struct UnstructuredGrid {
  std::vector<double> points;              // x, y, z per point
  std::vector<std::int64_t> connectivity;  // point indices, cell after cell
  std::vector<std::int64_t> offsets;       // end of each cell in `connectivity`
  std::vector<std::uint8_t> types;         // CellType per cell
  std::vector<DataArray> point_data;
  std::vector<DataArray> cell_data;
};

// A grid of simplices (triangles: 3 nodes per cell, tetrahedra: 4): `points` x, y, z per point,
// `connectivity` the point indices cell after cell. The one place the offsets and cell types of
// Riley's meshes, fields and wall surfaces are written.
template <class Index>
UnstructuredGrid simplex_grid(std::vector<double> points, std::span<const Index> connectivity,
                              int nodes_per_cell) {
  UnstructuredGrid grid;
  grid.points = std::move(points);
  grid.connectivity.assign(connectivity.begin(), connectivity.end());
  const std::size_t cells = connectivity.size() / static_cast<std::size_t>(nodes_per_cell);
  grid.offsets.resize(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    grid.offsets[c] = static_cast<std::int64_t>((c + 1) * static_cast<std::size_t>(nodes_per_cell));
  }
  grid.types.assign(cells, static_cast<std::uint8_t>(nodes_per_cell == 3 ? CellType::triangle
                                                                         : CellType::tetrahedron));
  return grid;
}

void write_vtp(const std::filesystem::path& path, const PolyData& data);
void write_vtu(const std::filesystem::path& path, const UnstructuredGrid& grid);

// Reads a .vtp or .vtu written by this module (raw appended binary). Point/cell arrays come back
// in file order; "Points" is returned in `points`. Throws std::runtime_error on anything else.
struct VtkFileContents {
  std::string type;  // "PolyData" or "UnstructuredGrid"
  std::size_t point_count = 0;
  std::size_t cell_count = 0;
  std::vector<double> points;
  std::vector<DataArray> point_data;
  std::vector<DataArray> cell_data;
  std::vector<DataArray> other_arrays;  // connectivity, offsets, types
};
VtkFileContents read_vtk_xml(const std::filesystem::path& path);

// A .pvd time-series index. Each add() rewrites the index atomically, so the .pvd always lists
// exactly the data files that exist completely. File names are stored relative to the .pvd.
class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path pvd_path);
  void add(double time, const std::filesystem::path& data_file);
  const std::filesystem::path& path() const { return path_; }
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double time;
    std::string file;
  };
  std::filesystem::path path_;
  std::vector<Entry> entries_;
};

}  // namespace riley::io
