// The module layering of docs/developer-guide.md, checked on the sources: a file of module M
// includes only M's own headers and those of the modules M may use (below it), so there is no
// include cycle between modules and no module includes one above it. The table is the one the
// CMake DEPENDS lines state; a new dependency is a decision: change both.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

fs::path source_directory() {
  const char* dir = std::getenv("RILEY_SOURCE_DIR");
  return dir != nullptr ? fs::path(dir) : fs::path(RILEY_TEST_SOURCE_DIR);
}

// What each module may include besides itself (bottom-up). "riley" is the generated
// riley/version.hpp.
const std::map<std::string, std::set<std::string>>& allowed() {
  static const std::map<std::string, std::set<std::string>> table{
      {"core", {}},
      {"io", {"core"}},
      {"history", {"core"}},
      {"flows", {"core"}},
      {"reference", {"core"}},
      {"validity", {"core"}},
      {"mesh", {"core"}},
      {"particles", {"core", "history", "flows"}},
      {"dem", {"core", "io", "particles", "mesh"}},
      {"fem", {"core", "io", "mesh"}},
      {"recovery", {"core", "mesh"}},
      {"coupling", {"core", "io", "flows", "particles", "mesh", "recovery", "dem"}},
      {"sim",
       {"core", "io", "history", "flows", "particles", "dem", "mesh", "fem", "recovery", "coupling",
        "validity", "riley"}},
      {"app",
       {"core", "io", "history", "flows", "particles", "dem", "mesh", "fem", "recovery", "coupling",
        "validity", "sim", "riley"}},
  };
  return table;
}

// Depth-first: a module never reaches itself through the table.
bool reaches(const std::string& from, const std::string& target, std::set<std::string>& seen) {
  for (const std::string& next : allowed().at(from)) {
    if (next == "riley") continue;
    if (next == target) return true;
    if (seen.insert(next).second && reaches(next, target, seen)) return true;
  }
  return false;
}

TEST(Layering, TheModuleTableHasNoCycle) {
  for (const auto& [module, uses] : allowed()) {
    std::set<std::string> seen;
    EXPECT_FALSE(reaches(module, module, seen)) << module << " depends on itself";
  }
}

TEST(Layering, EveryIncludeIsOfTheModuleOrOfOneBelowIt) {
  const std::regex include(R"re(#include "([a-z_]+)/)re");
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(source_directory() / "src")) {
    const fs::path& path = entry.path();
    if (path.extension() != ".hpp" && path.extension() != ".cpp") continue;
    const std::string module = fs::relative(path, source_directory() / "src").begin()->string();
    ASSERT_TRUE(allowed().contains(module)) << "src/" << module << " is not in the module table";
    ++files;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      const std::string used = m[1].str();
      if (used == module) continue;
      EXPECT_TRUE(allowed().at(module).contains(used))
          << fs::relative(path, source_directory()).string() << " (module " << module
          << ") includes " << used << "/: " << line;
    }
  }
  EXPECT_GT(files, 300u);
}

}  // namespace
