// The declared case schema (sim/case_schema.hpp): the reference tables in docs/ are the
// declarations (a changed key fails here until scripts/update-case-reference.sh is run), every
// group is documented once, `riley keys --format json` carries every field, the registries name
// each model once, and a key a run type does not read is refused with its line and the run type.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "dem/contact_laws/contact_law_registry.hpp"
#include "flows/flow_kind.hpp"
#include "history/history_kernels.hpp"
#include "particles/forces/force_laws.hpp"
#include "sim/case_schema.hpp"
#include "sim/run_case.hpp"
#include "sim/run_in_process.hpp"

namespace fs = std::filesystem;

namespace riley::sim {
namespace {

fs::path source_directory() {
  const char* dir = std::getenv("RILEY_SOURCE_DIR");
  return dir != nullptr ? fs::path(dir) : fs::path(RILEY_TEST_SOURCE_DIR);
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The generated blocks of the reference pages: group name → (file, table).
std::multimap<std::string, std::pair<std::string, std::string>> reference_blocks() {
  std::multimap<std::string, std::pair<std::string, std::string>> blocks;
  std::vector<fs::path> pages{source_directory() / "docs/case-reference.md"};
  for (const auto& entry : fs::directory_iterator(source_directory() / "docs/case-reference")) {
    if (entry.path().extension() == ".md") pages.push_back(entry.path());
  }
  const std::regex block(R"(<!-- keys: (\w+) -->\n([\s\S]*?)<!-- end keys -->)");
  for (const fs::path& page : pages) {
    const std::string text = read_file(page);
    for (std::sregex_iterator m(text.begin(), text.end(), block), end; m != end; ++m) {
      blocks.emplace((*m)[1].str(), std::make_pair(page.filename().string(), (*m)[2].str()));
    }
  }
  return blocks;
}

TEST(CaseSchema, TheReferenceTablesAreTheDeclarations) {
  const auto blocks = reference_blocks();
  for (const core::KeyGroup* group : all_key_groups()) {
    ASSERT_EQ(blocks.count(group->name), 1u)
        << "the key group '" << group->name << "' needs exactly one <!-- keys: " << group->name
        << " --> block in docs/case-reference*.md";
    const auto& [page, table] = blocks.find(group->name)->second;
    EXPECT_EQ(table, group_markdown(*group))
        << page << ": the table of '" << group->name
        << "' differs from the declared keys; run scripts/update-case-reference.sh";
  }
  // No block names a group that does not exist.
  std::set<std::string> names;
  for (const core::KeyGroup* g : all_key_groups()) names.insert(g->name);
  for (const auto& [name, where] : blocks) {
    EXPECT_TRUE(names.contains(name)) << where.first << ": no key group '" << name << "'";
  }
}

TEST(CaseSchema, EveryKeyIsDocumentedAndReadBySomeRunType) {
  std::size_t keys = 0;
  for (const core::KeyGroup* group : all_key_groups()) {
    EXPECT_FALSE(run_types_of(*group).empty()) << group->name;
    for (const core::KeySpec& k : group->keys) {
      ++keys;
      EXPECT_FALSE(k.doc.empty()) << k.key;
      EXPECT_FALSE(k.default_text.empty()) << k.key;
    }
  }
  EXPECT_GT(keys, 150u);  // the whole case vocabulary (199 keys when this was written)
}

TEST(CaseSchema, JsonHasEveryFieldOfEveryKey) {
  const std::string json = keys_json(all_key_groups());
  std::size_t objects = 0;
  for (std::size_t at = json.find("{\"key\":"); at != std::string::npos;
       at = json.find("{\"key\":", at + 1)) {
    ++objects;
    // An object ends with its run_types array ("]}"; braces inside strings are no end).
    const std::string object = json.substr(at, json.find("]}", at) + 2 - at);
    for (const char* field :
         {"\"type\":", "\"unit\":", "\"default\":", "\"doc\":", "\"run_types\":[\""}) {
      EXPECT_NE(object.find(field), std::string::npos) << field << " in " << object;
    }
  }
  std::size_t declared = 0;
  for (const core::KeyGroup* g : all_key_groups()) declared += g->keys.size();
  EXPECT_EQ(objects, declared);
  EXPECT_EQ(json.front(), '[');
  EXPECT_NE(json.find("\"key\":\"forces.history.window\""), std::string::npos);
}

template <class List>
void expect_unique_names(const char* registry) {
  std::set<std::string_view> names(List::names.begin(), List::names.end());
  EXPECT_EQ(names.size(), List::size) << registry << " names a model twice";
}

TEST(Registries, EveryModelHasOneNameAndADoc) {
  expect_unique_names<particles::DragLaws>("drag laws");
  expect_unique_names<particles::ShearLiftLaws>("shear lift laws");
  expect_unique_names<particles::SpinLiftLaws>("spin lift laws");
  expect_unique_names<particles::TorqueLaws>("torque laws");
  expect_unique_names<dem::ContactLaws>("contact laws");
  expect_unique_names<flows::AnalyticFlows>("flows");
  expect_unique_names<history::HistoryKernels>("history kernels");
  particles::DragLaws::for_each([](auto law) {
    // riley check compares Re_d with this range: Stokes' own range is Re_d < 1.
    EXPECT_GE(decltype(law)::info.max_reynolds, 1.0) << decltype(law)::info.name;
    EXPECT_FALSE(decltype(law)::info.doc.empty());
  });
  flows::AnalyticFlows::for_each([](auto flow) {
    EXPECT_FALSE(decltype(flow)::info.doc.empty());
    // The flow the parameters make has the registry's name.
    EXPECT_EQ(flows::make_flow(decltype(flow){})->name(), decltype(flow)::info.name);
  });
}

// ---- bad input: a key the run type does not read --------------------------------------------
std::string refusal(const std::string& text, std::vector<std::string> overrides = {}) {
  try {
    (void)test::run_in_process(text, test::sim_scratch("refused"), std::move(overrides));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kSettling = R"([time]
end = 0.01
step = 0.001
[fluid]
density = 1000.0
viscosity = 1e-6
[particles]
density = 2500.0
radius = 1e-4
[[particles.release]]
positions = [[0.0, 0.0, 0.0]]
[dem]
young_modulus = 1e9
)";

TEST(UnusedKeys, AKeyOfAnotherRunTypeNamesItsLineAndTheRunTypes) {
  const std::string message = refusal(kSettling);
  // case.toml line 13 holds young_modulus; the dem table is read by dem, frozen_flow, coupled.
  EXPECT_NE(message.find("case.toml:13:"), std::string::npos) << message;
  EXPECT_NE(message.find("'dem.young_modulus' has no effect in a [simulation] type = "
                         "\"particles\" run: it is read by type = \"dem\", \"frozen_flow\", "
                         "\"coupled\""),
            std::string::npos)
      << message;
  EXPECT_FALSE(fs::exists(test::sim_scratch("refused") / "case.resolved.toml"));
}

TEST(UnusedKeys, AKeyOfTheRunTypeThisCaseDoesNotUseQuotesItsDoc) {
  // fluid.consistency belongs to a power-law fluid; this case's fluid is Newtonian.
  const std::string text = R"([simulation]
type = "fluid"
[mesh]
file = "no_such.msh"
[time]
end = 1.0
step = 0.1
[fluid]
density = 1000.0
viscosity = 1e-3
consistency = 0.5
[fluid.boundaries.wall]
type = "no_slip"
)";
  const std::string message = refusal(text);
  EXPECT_NE(message.find("case.toml:11:"), std::string::npos) << message;
  EXPECT_NE(message.find("'fluid.consistency' has no effect in this case (K in μ_eff"),
            std::string::npos)
      << message;
}

TEST(UnusedKeys, AnUnknownKeyIsStillUnknownWithASuggestion) {
  const std::string message = refusal(kSettling, {"forces.histroy.method=\"none\""});
  EXPECT_NE(message.find("unknown key 'forces.histroy.method' (did you mean "
                         "'forces.history.method'?)"),
            std::string::npos)
      << message;
}

TEST(UnusedKeys, MovingDemWallsAreRefusedWhereTheFlowCannotSeeThem) {
  const std::string text = R"([simulation]
type = "frozen_flow"
[time]
end = 0.01
step = 1e-4
[fluid]
density = 1000.0
viscosity = 1e-6
[mesh.box]
cells = [2, 2, 2]
[fluid.flow]
type = "uniform"
)" + riley::test::box_walls() +
                           R"([[particles.release]]
positions = [[0.5, 0.5, 0.5]]
radius = 0.01
density = 2000.0
[dem]
young_modulus = 1e7
max_impact_speed = 1.0
[[dem.walls]]
type = "plane"
point = [0.0, 0.0, 0.1]
normal = [0.0, 0.0, 1.0]
angular_velocity = [0.0, 0.0, 3.0]
)";
  const std::string message = refusal(text);
  EXPECT_NE(message.find("case.toml:31:"), std::string::npos) << message;
  EXPECT_NE(message.find("'dem.walls[0].angular_velocity': a moving wall has no effect on the "
                         "flow of a [simulation] type = \"frozen_flow\" run"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace riley::sim
