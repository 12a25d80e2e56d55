#include "mesh/gmsh_reader.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "core/error.hpp"
#include "core/log.hpp"
#include "mesh/msh_cursor.hpp"

namespace riley::mesh {
namespace {

using core::InputError;

// Number of nodes of each gmsh element type (gmsh manual, "MSH file format", element types),
// needed to skip the types Riley does not use in binary files.
int nodes_of_element_type(long long type) {
  static const std::map<long long, int> counts = {
      {1, 2},   {2, 3},   {3, 4},   {4, 4},   {5, 8},   {6, 6},   {7, 5},   {8, 3},   {9, 6},
      {10, 9},  {11, 10}, {12, 27}, {13, 18}, {14, 14}, {15, 1},  {16, 8},  {17, 20}, {18, 15},
      {19, 13}, {20, 9},  {21, 10}, {22, 12}, {23, 15}, {24, 15}, {25, 21}, {26, 4},  {27, 5},
      {28, 6},  {29, 20}, {30, 35}, {31, 56}, {92, 64}, {93, 125}};
  const auto it = counts.find(type);
  return it == counts.end() ? -1 : it->second;
}

std::string element_type_name(long long type) {
  switch (type) {
    case 1:
      return "2-node line";
    case 2:
      return "3-node triangle";
    case 3:
      return "4-node quadrangle";
    case 4:
      return "4-node tetrahedron";
    case 5:
      return "8-node hexahedron";
    case 6:
      return "6-node prism";
    case 7:
      return "5-node pyramid";
    case 15:
      return "1-node point";
    default:
      return fmt::format("gmsh element type {}", type);
  }
}

struct ElementBlock {
  int entity_dimension = 0;
  int entity_tag = 0;
  long long type = 0;
  std::vector<long long> element_tags;
  std::vector<long long> node_tags;  // nodes_of_element_type(type) per element
};

struct MshContents {
  std::map<std::pair<int, int>, std::string> physical_names;             // (dim, tag) → name
  std::map<std::pair<int, int>, std::vector<int>> entity_physical_tags;  // (dim, entity) → tags
  bool has_entities = false;
  bool has_nodes = false;
  bool has_elements = false;
  std::vector<long long> node_tags;
  std::vector<double> coordinates;
  std::vector<ElementBlock> blocks;
};

void read_mesh_format(MshCursor& in) {
  if (in.token("$MeshFormat") != "$MeshFormat") {
    in.fail("not a gmsh mesh: the file must start with $MeshFormat");
  }
  const std::string version(in.token("the format version"));
  const long long file_type = in.read_int("the file type");
  const long long data_size = in.read_int("the data size");
  if (version != "4.1") {
    const std::string how =
        "Riley reads MSH 4.1 only: convert with `gmsh FILE.msh -save -format msh41 -o NEW.msh` "
        "or set Mesh.MshFileVersion = 4.1 before meshing";
    if (version.rfind("2.", 0) == 0 || version.rfind("4.0", 0) == 0 ||
        version.rfind("3.", 0) == 0) {
      in.fail(fmt::format("MSH format version {} is not supported. {}", version, how));
    }
    in.fail(fmt::format("unknown MSH format version '{}'. {}", version, how));
  }
  if (file_type != 0 && file_type != 1)
    in.fail(fmt::format("file type must be 0 (ASCII) or 1 (binary), found {}", file_type));
  if (data_size != 8)
    in.fail(fmt::format("data size must be 8 (sizeof(size_t)), found {}", data_size));
  if (file_type == 1) {
    in.skip_newline();
    in.set_binary(true);
    in.set_section("MeshFormat");
    const long long one = in.read_int("the endianness marker");
    if (one != 1)
      in.fail("this binary mesh was written with another byte order (endianness marker is not 1)");
  }
  in.expect_end("MeshFormat");
}

void read_physical_names(MshCursor& in, MshContents& msh) {
  const bool binary = in.binary();
  in.set_binary(false);  // $PhysicalNames is text in binary files too
  const long long count = in.read_size("the number of physical names");
  for (long long i = 0; i < count; ++i) {
    const auto dim = static_cast<int>(in.read_int("a physical group dimension"));
    const auto tag = static_cast<int>(in.read_int("a physical tag"));
    msh.physical_names[{dim, tag}] = in.quoted("physical name");
  }
  in.expect_end("PhysicalNames");
  in.set_binary(binary);
}

void read_entities(MshCursor& in, MshContents& msh) {
  msh.has_entities = true;
  long long counts[4];
  counts[0] = in.read_size("the number of points");
  counts[1] = in.read_size("the number of curves");
  counts[2] = in.read_size("the number of surfaces");
  counts[3] = in.read_size("the number of volumes");
  for (int dim = 0; dim < 4; ++dim) {
    for (long long i = 0; i < counts[dim]; ++i) {
      const auto tag = static_cast<int>(in.read_int("an entity tag"));
      const int box_values = dim == 0 ? 3 : 6;  // a point has X Y Z, others a bounding box
      for (int k = 0; k < box_values; ++k) in.read_double("entity coordinates");
      const long long physical_count = in.read_size("the number of physical tags");
      std::vector<int>& tags = msh.entity_physical_tags[{dim, tag}];
      for (long long p = 0; p < physical_count; ++p) {
        tags.push_back(static_cast<int>(in.read_int("a physical tag")));
      }
      if (dim > 0) {
        const long long bounding = in.read_size("the number of bounding entities");
        for (long long b = 0; b < bounding; ++b) in.read_int("a bounding entity tag");
      }
    }
  }
  in.expect_end("Entities");
}

void read_nodes(MshCursor& in, MshContents& msh) {
  msh.has_nodes = true;
  const long long blocks = in.read_size("the number of node blocks");
  const long long total = in.read_size("the number of nodes");
  in.read_size("the minimum node tag");
  in.read_size("the maximum node tag");
  msh.node_tags.reserve(static_cast<std::size_t>(total));
  msh.coordinates.reserve(3 * static_cast<std::size_t>(total));
  for (long long b = 0; b < blocks; ++b) {
    const auto entity_dimension = static_cast<int>(in.read_int("the entity dimension"));
    in.read_int("the entity tag");
    const long long parametric = in.read_int("the parametric flag");
    const long long count = in.read_size("the number of nodes in the block");
    const std::size_t first = msh.node_tags.size();
    for (long long i = 0; i < count; ++i) msh.node_tags.push_back(in.read_size("a node tag"));
    for (long long i = 0; i < count; ++i) {
      for (int c = 0; c < 3; ++c) msh.coordinates.push_back(in.read_double("a node coordinate"));
      if (parametric != 0) {
        for (int p = 0; p < entity_dimension; ++p) in.read_double("a parametric coordinate");
      }
    }
    if (msh.node_tags.size() != first + static_cast<std::size_t>(count))
      in.fail("inconsistent node block");
  }
  if (static_cast<long long>(msh.node_tags.size()) != total) {
    in.fail(fmt::format("the $Nodes header announces {} nodes, the blocks hold {}", total,
                        msh.node_tags.size()));
  }
  in.expect_end("Nodes");
}

void read_elements(MshCursor& in, MshContents& msh) {
  msh.has_elements = true;
  const long long blocks = in.read_size("the number of element blocks");
  in.read_size("the number of elements");
  in.read_size("the minimum element tag");
  in.read_size("the maximum element tag");
  for (long long b = 0; b < blocks; ++b) {
    ElementBlock block;
    block.entity_dimension = static_cast<int>(in.read_int("the entity dimension"));
    block.entity_tag = static_cast<int>(in.read_int("the entity tag"));
    block.type = in.read_int("the element type");
    const long long count = in.read_size("the number of elements in the block");
    const int nodes = nodes_of_element_type(block.type);
    if (nodes < 0) in.fail(fmt::format("unknown gmsh element type {}", block.type));
    block.element_tags.reserve(static_cast<std::size_t>(count));
    block.node_tags.reserve(static_cast<std::size_t>(count) * nodes);
    for (long long i = 0; i < count; ++i) {
      block.element_tags.push_back(in.read_size("an element tag"));
      for (int k = 0; k < nodes; ++k)
        block.node_tags.push_back(in.read_size("an element node tag"));
    }
    msh.blocks.push_back(std::move(block));
  }
  in.expect_end("Elements");
}

MshContents parse_msh(std::string_view bytes, const std::string& file) {
  MshCursor in(bytes, file);
  read_mesh_format(in);
  MshContents msh;
  while (!in.at_end()) {
    const bool binary = in.binary();
    in.set_binary(false);
    const std::string_view header = in.token("a section header");
    in.set_binary(binary);
    if (header.empty() || header[0] != '$')
      in.fail(fmt::format("expected a section header ($Name), found '{}'", header.substr(0, 40)));
    const std::string section(header.substr(1));
    in.set_section(section);
    if (binary) in.skip_newline();
    if (section == "PhysicalNames") {
      read_physical_names(in, msh);
    } else if (section == "Entities") {
      read_entities(in, msh);
    } else if (section == "Nodes") {
      read_nodes(in, msh);
    } else if (section == "Elements") {
      read_elements(in, msh);
    } else {
      if (section == "PartitionedEntities") {
        core::warn("{}: partitioned mesh: physical groups of partitioned entities are not read",
                   file);
      }
      in.skip_section(section);
    }
    in.set_section("");
  }
  if (!msh.has_nodes) in.fail("missing $Nodes section");
  if (!msh.has_elements) in.fail("missing $Elements section");
  return msh;
}

std::string group_name(const MshContents& msh, int dim, int tag) {
  const auto it = msh.physical_names.find({dim, tag});
  return it != msh.physical_names.end() ? it->second : fmt::format("physical_{}", tag);
}

// Maps gmsh node tags to indices 0..N-1 (file order).
class NodeTagMap {
 public:
  explicit NodeTagMap(const std::vector<long long>& tags) {
    long long max_tag = 0;
    for (const long long t : tags) max_tag = std::max(max_tag, t);
    dense_ = max_tag <= 4 * static_cast<long long>(tags.size()) + 16;
    if (dense_) {
      table_.assign(static_cast<std::size_t>(max_tag) + 1, -1);
      for (std::size_t i = 0; i < tags.size(); ++i) table_[tags[i]] = static_cast<Index>(i);
    } else {
      for (std::size_t i = 0; i < tags.size(); ++i) sparse_[tags[i]] = static_cast<Index>(i);
    }
  }
  Index operator()(long long tag) const {
    if (dense_) return tag >= 0 && tag < static_cast<long long>(table_.size()) ? table_[tag] : -1;
    const auto it = sparse_.find(tag);
    return it == sparse_.end() ? -1 : it->second;
  }

 private:
  bool dense_ = true;
  std::vector<Index> table_;
  std::unordered_map<long long, Index> sparse_;
};

MeshInput assemble_input(const MshContents& msh, const std::string& file) {
  MeshInput input;
  input.source = file;
  bool has_tetrahedra = false;
  bool has_triangles = false;
  for (const ElementBlock& b : msh.blocks) {
    has_tetrahedra = has_tetrahedra || (b.type == 4 && !b.element_tags.empty());
    has_triangles = has_triangles || (b.type == 2 && !b.element_tags.empty());
  }
  if (!has_tetrahedra && !has_triangles) {
    throw InputError(file,
                     "no volume elements: the mesh has neither tetrahedra (3D) nor triangles (2D)");
  }
  input.dimension = has_tetrahedra ? 3 : 2;
  const long long volume_type = input.dimension == 3 ? 4 : 2;
  const long long face_type = input.dimension == 3 ? 2 : 1;
  const int volume_nodes = input.dimension + 1;
  const int face_nodes = input.dimension;

  input.node_tags = msh.node_tags;
  input.coordinates = msh.coordinates;
  const NodeTagMap index_of(msh.node_tags);
  auto node_index = [&](long long tag, long long element_tag) {
    const Index n = index_of(tag);
    if (n < 0) {
      throw InputError(file, fmt::format("element {} refers to node tag {}, which is not in $Nodes",
                                         element_tag, tag));
    }
    return n;
  };

  std::map<int, std::size_t> boundary_of_tag;  // physical tag → index in input.boundaries
  std::map<int, std::size_t> region_of_tag;
  std::map<long long, long long> ignored;  // element type → count
  for (const ElementBlock& b : msh.blocks) {
    const std::size_t count = b.element_tags.size();
    const auto physical = msh.entity_physical_tags.find({b.entity_dimension, b.entity_tag});
    const std::vector<int> no_tags;
    const std::vector<int>& tags =
        physical != msh.entity_physical_tags.end() ? physical->second : no_tags;
    if (b.type == volume_type) {
      const auto first_element = static_cast<Index>(input.elements.size() / volume_nodes);
      for (std::size_t i = 0; i < count; ++i) {
        input.element_tags.push_back(b.element_tags[i]);
        for (int k = 0; k < volume_nodes; ++k) {
          input.elements.push_back(
              node_index(b.node_tags[i * volume_nodes + k], b.element_tags[i]));
        }
      }
      for (const int tag : tags) {
        auto [it, inserted] = region_of_tag.try_emplace(tag, input.regions.size());
        if (inserted) input.regions.push_back({group_name(msh, input.dimension, tag), tag, {}, {}});
        std::vector<Index>& members = input.regions[it->second].elements;
        for (std::size_t i = 0; i < count; ++i)
          members.push_back(first_element + static_cast<Index>(i));
      }
    } else if (b.type == face_type) {
      // Faces only matter as members of physical groups (named boundaries).
      for (const int tag : tags) {
        auto [it, inserted] = boundary_of_tag.try_emplace(tag, input.boundaries.size());
        if (inserted)
          input.boundaries.push_back({group_name(msh, input.dimension - 1, tag), tag, {}, {}});
        std::vector<Index>& faces = input.boundaries[it->second].faces;
        for (std::size_t i = 0; i < count; ++i) {
          for (int k = 0; k < face_nodes; ++k) {
            faces.push_back(node_index(b.node_tags[i * face_nodes + k], b.element_tags[i]));
          }
        }
      }
    } else if (count > 0) {
      ignored[b.type] += static_cast<long long>(count);
    }
  }
  if (!ignored.empty()) {
    std::string list;
    for (const auto& [type, n] : ignored) {
      list += fmt::format("{}{} × {}", list.empty() ? "" : ", ", n, element_type_name(type));
    }
    core::warn("{}: ignored elements Riley does not use in a {}D mesh: {}", file, input.dimension,
               list);
  }
  return input;
}

std::string read_file_bytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path.string(), "cannot open the mesh file");
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return std::move(bytes).str();
}

}  // namespace

MeshInput read_gmsh_input(const std::filesystem::path& path) {
  const std::string bytes = read_file_bytes(path);
  const MshContents msh = parse_msh(bytes, path.string());
  return assemble_input(msh, path.string());
}

Mesh read_gmsh(const std::filesystem::path& path, const BuildOptions& options) {
  return build_mesh(read_gmsh_input(path), options);
}

}  // namespace riley::mesh
