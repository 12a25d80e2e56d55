#include "io/vtk_xml.hpp"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace riley::io {

std::size_t DataArray::tuple_count() const {
  const std::size_t n = std::visit([](const auto& v) { return v.size(); }, values);
  return components > 0 ? n / static_cast<std::size_t>(components) : 0;
}

namespace {

const char* vtk_type_name(const DataArray& a) {
  if (std::holds_alternative<std::vector<double>>(a.values)) return "Float64";
  if (std::holds_alternative<std::vector<std::int64_t>>(a.values)) return "Int64";
  return "UInt8";
}

std::size_t byte_size(const DataArray& a) {
  return std::visit([](const auto& v) { return v.size() * sizeof(v[0]); }, a.values);
}

const char* bytes_of(const DataArray& a) {
  return std::visit([](const auto& v) { return reinterpret_cast<const char*>(v.data()); },
                    a.values);
}

// Collects the XML header lines and the appended binary blocks of one file.
class AppendedWriter {
 public:
  void array(std::ostream& xml, const DataArray& a, const char* indent) {
    xml << indent << "<DataArray type=\"" << vtk_type_name(a) << "\" Name=\"" << a.name
        << "\" NumberOfComponents=\"" << a.components << "\" format=\"appended\" offset=\""
        << offset_ << "\"/>\n";
    offset_ += sizeof(std::uint64_t) + byte_size(a);
    arrays_.push_back(&a);
  }
  void write_binary(std::ostream& out) const {
    out << "  <AppendedData encoding=\"raw\">\n   _";
    for (const DataArray* a : arrays_) {
      const std::uint64_t n = byte_size(*a);
      out.write(reinterpret_cast<const char*>(&n), sizeof n);
      out.write(bytes_of(*a), static_cast<std::streamsize>(n));
    }
    out << "\n  </AppendedData>\n</VTKFile>\n";
  }

 private:
  std::size_t offset_ = 0;
  std::vector<const DataArray*> arrays_;
};

void check_tuples(const DataArray& a, std::size_t expected, const char* where) {
  if (a.tuple_count() != expected) {
    throw std::logic_error(fmt::format("VTK array '{}' has {} tuples, expected {} ({})", a.name,
                                       a.tuple_count(), expected, where));
  }
}

}  // namespace

void write_vtp(const std::filesystem::path& path, const PolyData& data) {
  const std::size_t n = data.points.size() / 3;
  const DataArray points{"Points", 3, data.points};
  DataArray connectivity{"connectivity", 1, std::vector<std::int64_t>(n)};
  DataArray offsets{"offsets", 1, std::vector<std::int64_t>(n)};
  auto& c = std::get<std::vector<std::int64_t>>(connectivity.values);
  auto& o = std::get<std::vector<std::int64_t>>(offsets.values);
  for (std::size_t i = 0; i < n; ++i) {
    c[i] = static_cast<std::int64_t>(i);
    o[i] = static_cast<std::int64_t>(i + 1);
  }
  for (const DataArray& a : data.point_data) check_tuples(a, n, "point data");

  AppendedWriter appended;
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      << "      <PointData>\n";
  for (const DataArray& a : data.point_data) appended.array(xml, a, "        ");
  xml << "      </PointData>\n      <Points>\n";
  appended.array(xml, points, "        ");
  xml << "      </Points>\n      <Verts>\n";
  appended.array(xml, connectivity, "        ");
  appended.array(xml, offsets, "        ");
  xml << "      </Verts>\n    </Piece>\n  </PolyData>\n";
  write_atomically(path, [&](std::ostream& out) {
    out << xml.str();
    appended.write_binary(out);
  });
}

void write_vtu(const std::filesystem::path& path, const UnstructuredGrid& grid) {
  const std::size_t n = grid.points.size() / 3;
  const std::size_t cells = grid.types.size();
  if (grid.offsets.size() != cells) throw std::logic_error("VTU: offsets and types differ in size");
  for (const DataArray& a : grid.point_data) check_tuples(a, n, "point data");
  for (const DataArray& a : grid.cell_data) check_tuples(a, cells, "cell data");
  const DataArray points{"Points", 3, grid.points};
  const DataArray connectivity{"connectivity", 1, grid.connectivity};
  const DataArray offsets{"offsets", 1, grid.offsets};
  const DataArray types{"types", 1, grid.types};

  AppendedWriter appended;
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << cells << "\">\n"
      << "      <PointData>\n";
  for (const DataArray& a : grid.point_data) appended.array(xml, a, "        ");
  xml << "      </PointData>\n      <CellData>\n";
  for (const DataArray& a : grid.cell_data) appended.array(xml, a, "        ");
  xml << "      </CellData>\n      <Points>\n";
  appended.array(xml, points, "        ");
  xml << "      </Points>\n      <Cells>\n";
  appended.array(xml, connectivity, "        ");
  appended.array(xml, offsets, "        ");
  appended.array(xml, types, "        ");
  xml << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  write_atomically(path, [&](std::ostream& out) {
    out << xml.str();
    appended.write_binary(out);
  });
}

// ---------------------------------------------------------------------------------------------
namespace {

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t start = tag.find(key);
  if (start == std::string::npos) return {};
  const std::size_t begin = start + key.size();
  return tag.substr(begin, tag.find('"', begin) - begin);
}

}  // namespace

VtkFileContents read_vtk_xml(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string file = buffer.str();
  const std::size_t data_tag = file.find("<AppendedData");
  if (data_tag == std::string::npos) throw std::runtime_error(path.string() + ": no AppendedData");
  const std::size_t underscore = file.find('_', data_tag);
  const std::string header = file.substr(0, data_tag);

  VtkFileContents contents;
  const std::size_t vtk_file = header.find("<VTKFile");
  contents.type = attribute(header.substr(vtk_file, header.find('>', vtk_file) - vtk_file), "type");
  const std::size_t piece = header.find("<Piece");
  const std::string piece_tag = header.substr(piece, header.find('>', piece) - piece);
  contents.point_count = std::stoul(attribute(piece_tag, "NumberOfPoints"));
  const std::string cells =
      attribute(piece_tag, contents.type == "PolyData" ? "NumberOfVerts" : "NumberOfCells");
  contents.cell_count = cells.empty() ? 0 : std::stoul(cells);

  enum class Section { none, point_data, cell_data, points, other } section = Section::none;
  std::size_t position = piece;
  while (true) {
    const std::size_t open = header.find('<', position + 1);
    if (open == std::string::npos) break;
    const std::size_t close = header.find('>', open);
    const std::string tag = header.substr(open, close - open + 1);
    position = open;
    if (tag.starts_with("<PointData"))
      section = Section::point_data;
    else if (tag.starts_with("<CellData"))
      section = Section::cell_data;
    else if (tag.starts_with("<Points"))
      section = Section::points;
    else if (tag.starts_with("<Verts") || tag.starts_with("<Cells"))
      section = Section::other;
    else if (tag.starts_with("</"))
      section = Section::none;
    if (!tag.starts_with("<DataArray")) continue;

    DataArray a;
    a.name = attribute(tag, "Name");
    const std::string components = attribute(tag, "NumberOfComponents");
    a.components = components.empty() ? 1 : std::stoi(components);
    const std::size_t offset = std::stoul(attribute(tag, "offset"));
    const char* block = file.data() + underscore + 1 + offset;
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, block, sizeof bytes);
    if (underscore + 1 + offset + sizeof bytes + bytes > file.size()) {
      throw std::runtime_error(path.string() + ": truncated data array " + a.name);
    }
    const char* data = block + sizeof bytes;
    const std::string type = attribute(tag, "type");
    if (type == "Float64") {
      std::vector<double> v(bytes / sizeof(double));
      if (bytes > 0) std::memcpy(v.data(), data, bytes);  // (empty arrays: v.data() may be null)
      a.values = std::move(v);
    } else if (type == "Int64") {
      std::vector<std::int64_t> v(bytes / sizeof(std::int64_t));
      if (bytes > 0) std::memcpy(v.data(), data, bytes);  // (empty arrays: v.data() may be null)
      a.values = std::move(v);
    } else if (type == "UInt8") {
      std::vector<std::uint8_t> v(bytes);
      if (bytes > 0) std::memcpy(v.data(), data, bytes);  // (empty arrays: v.data() may be null)
      a.values = std::move(v);
    } else {
      throw std::runtime_error(path.string() + ": unsupported array type " + type);
    }
    switch (section) {
      case Section::point_data:
        contents.point_data.push_back(std::move(a));
        break;
      case Section::cell_data:
        contents.cell_data.push_back(std::move(a));
        break;
      case Section::points:
        contents.points = std::get<std::vector<double>>(a.values);
        break;
      default:
        contents.other_arrays.push_back(std::move(a));
        break;
    }
  }
  return contents;
}

// ---------------------------------------------------------------------------------------------
PvdSeries::PvdSeries(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) {}

void PvdSeries::add(double time, const std::filesystem::path& data_file) {
  const std::filesystem::path base = path_.has_parent_path() ? path_.parent_path() : ".";
  entries_.push_back({time, std::filesystem::relative(data_file, base).generic_string()});
  write_atomically(path_, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
           "  <Collection>\n";
    for (const Entry& e : entries_) {
      out << fmt::format("    <DataSet timestep=\"{}\" part=\"0\" file=\"{}\"/>\n", e.time, e.file);
    }
    out << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace riley::io
