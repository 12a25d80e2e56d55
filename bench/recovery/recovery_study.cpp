// The full recovery study (thesis §4.4.2, Figs. 4.5–4.6): for one field and one mesh family,
// every method on levels n = 4, 8, ... (cubes per side of [0, 4]³), errors E₂ and E_max of u·∇u,
// Δu and ∇u, written as CSV (one line per level and method). Plots and the doc table come from
// bench/recovery/plot_study.py.
//   recovery_study --field sines --family irregular --levels 4,8,16,32 --out study.csv
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "recovery/convergence_study.hpp"

using namespace riley;
using namespace riley::recovery;

int main(int argc, char** argv) {
  std::string field_name = "sines", family_name = "irregular", levels_text = "4,8,16",
              out = "study.csv";
  std::string methods_text = "standard,l2,ppr,ffc";
  RecoveryOptions options;
  std::filesystem::path work = std::filesystem::temp_directory_path() / "riley_recovery_study";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--field")
      field_name = value;
    else if (key == "--family")
      family_name = value;
    else if (key == "--levels")
      levels_text = value;
    else if (key == "--methods")
      methods_text = value;
    else if (key == "--out")
      out = value;
    else if (key == "--work")
      work = value;
    else if (key == "--ppr-condition")
      options.ppr.max_condition = std::stod(value);
    else if (key == "--ppr-cap")
      options.ppr.max_cloud = std::stoi(value);
    else if (key == "--ffc-epsilon")
      options.ffc.epsilon = std::stod(value);
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  try {
    const TestField field = parse_test_field(field_name);
    const MeshFamily family = parse_mesh_family(family_name);
    std::vector<int> levels;
    std::vector<Method> methods;
    std::stringstream ls(levels_text), ms(methods_text);
    for (std::string item; std::getline(ls, item, ',');) levels.push_back(std::stoi(item));
    for (std::string item; std::getline(ms, item, ',');) methods.push_back(parse_method(item));
    const char* source = std::getenv("RILEY_SOURCE_DIR");
    const std::filesystem::path geo =
        std::filesystem::path(source != nullptr ? source : RILEY_SOURCE_DIR_DEFAULT) /
        "examples/recovery/cube.geo";

    std::ofstream csv(out);
    csv << "field,family,n,nodes,elements,h,method,e2_convective,emax_convective,e2_laplacian,emax_"
           "laplacian,"
           "e2_gradient,emax_gradient,fallbacks,mean_cloud,max_iterations,setup_s,pass_s,memory_"
           "bytes\n";
    for (const int n : levels) {
      const mesh::Mesh m = make_study_mesh(family, n, geo, work);
      const LevelResult level = run_study_level(m, n, field, methods, options);
      for (const MethodResult& r : level.methods) {
        const std::string line = fmt::format(
            "{},{},{},{},{},{:.6e},{},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{},{:.2f},{},{:.4f}"
            ",{:.4f},{}\n",
            field_name, family_name, n, level.nodes, level.elements, level.h, to_string(r.method),
            r.convective.e2, r.convective.e_max, r.laplacian.e2, r.laplacian.e_max, r.gradient.e2,
            r.gradient.e_max, r.report.fallback_nodes, r.report.mean_cloud_size,
            r.report.max_iterations, r.setup_seconds, r.pass_seconds, r.report.memory_bytes);
        csv << line;
        csv.flush();
        std::fputs(line.c_str(), stdout);
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "recovery_study: %s\n", e.what());
    return 1;
  }
  return 0;
}
