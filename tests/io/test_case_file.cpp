#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "io/case_file.hpp"

using riley::core::InputError;
using riley::io::CaseFile;
using riley::io::NumberRule;

namespace {

const char* kCase = R"([fluid]
density = 1000
viscosity = 1e-6

[particles]
densty = 1500
radius = 0.001
)";

// Runs `f` and returns the InputError message it throws (fails the test if it does not throw).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

}  // namespace

TEST(CaseFile, MisspeltKeyIsNamedWithItsLineAndASuggestion) {
  CaseFile c = CaseFile::parse(kCase, "case.toml");
  c.number("fluid.density", NumberRule::positive(), "kg/m^3");
  c.number("fluid.viscosity", NumberRule::positive(), "m^2/s");
  c.number("particles.density", 2500.0, NumberRule::positive(), "kg/m^3");
  c.number("particles.radius", NumberRule::positive(), "m");
  const std::string message = error_of([&] { c.reject_unknown_keys(); });
  EXPECT_NE(message.find("case.toml:6:1"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key 'particles.densty'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'particles.density'"), std::string::npos) << message;
}

TEST(CaseFile, NegativeViscosityIsRejectedWithLineAndExpectation) {
  CaseFile c = CaseFile::parse("[fluid]\nviscosity = -1e-6\n", "case.toml");
  const std::string message =
      error_of([&] { c.number("fluid.viscosity", NumberRule::positive(), "m^2/s"); });
  EXPECT_NE(message.find("case.toml:2:13"), std::string::npos) << message;
  EXPECT_NE(message.find("'fluid.viscosity' = -1e-06"), std::string::npos) << message;
  EXPECT_NE(message.find("a positive number (in m^2/s)"), std::string::npos) << message;
}

TEST(CaseFile, NanAndZeroRadiusAreRejected) {
  CaseFile c = CaseFile::parse("a = nan\nradius = 0\ninf_value = inf\n", "c.toml");
  EXPECT_NE(error_of([&] { c.number("a", NumberRule::any()); }).find("c.toml:1:5"),
            std::string::npos);
  EXPECT_NE(error_of([&] { c.number("radius", NumberRule::positive()); }).find("positive"),
            std::string::npos);
  EXPECT_NE(error_of([&] { c.number("inf_value", NumberRule::any()); }).find("finite"),
            std::string::npos);
}

TEST(CaseFile, WrongTypeIsRejected) {
  CaseFile c = CaseFile::parse("step = \"small\"\nflag = 1\n", "c.toml");
  EXPECT_NE(error_of([&] { c.number("step", NumberRule::positive()); }).find("\"small\""),
            std::string::npos);
  EXPECT_NE(error_of([&] { c.flag("flag", false); }).find("true or false"), std::string::npos);
}

TEST(CaseFile, MissingRequiredKeyIsNamed) {
  CaseFile c = CaseFile::parse("[time]\n", "c.toml");
  const std::string message = error_of([&] { c.number("time.end", NumberRule::positive(), "s"); });
  EXPECT_NE(message.find("missing required key 'time.end'"), std::string::npos) << message;
}

TEST(CaseFile, ChoiceListsAllowedValuesAndSuggests) {
  CaseFile c = CaseFile::parse("[forces]\ndrag = \"stoke\"\n", "c.toml");
  constexpr std::array<std::string_view, 2> kDrags{"stokes", "schiller_naumann"};
  const std::string message = error_of([&] { c.choice("forces.drag", "stokes", kDrags); });
  EXPECT_NE(message.find("one of \"stokes\", \"schiller_naumann\""), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean \"stokes\""), std::string::npos) << message;
}

TEST(CaseFile, IntegersAreAcceptedAsNumbersAndRangesChecked) {
  CaseFile c = CaseFile::parse("n = 3\nx = 2\n", "c.toml");
  EXPECT_EQ(c.integer("n", 1, 1, 10), 3);
  EXPECT_DOUBLE_EQ(c.number("x", NumberRule::positive()), 2.0);
  CaseFile d = CaseFile::parse("n = 30\n", "c.toml");
  EXPECT_NE(error_of([&] { d.integer("n", 1, 1, 10); }).find("between 1 and 10"),
            std::string::npos);
}

TEST(CaseFile, OverridesReplaceValuesAndAreNamedInErrors) {
  const std::vector<std::string> overrides{"time.step=0.005", "forces.history.method=none",
                                           "fluid.viscosity=-1"};
  CaseFile c = CaseFile::parse("[time]\nstep = 0.01\n", "c.toml", overrides);
  EXPECT_DOUBLE_EQ(c.number("time.step", NumberRule::positive()), 0.005);
  constexpr std::array<std::string_view, 2> kMethods{"none", "full"};
  EXPECT_EQ(c.choice("forces.history.method", "full", kMethods), "none");
  const std::string message =
      error_of([&] { c.number("fluid.viscosity", NumberRule::positive()); });
  EXPECT_NE(message.find("--set fluid.viscosity=-1"), std::string::npos) << message;
}

TEST(CaseFile, MalformedOverrideIsAnError) {
  const std::vector<std::string> overrides{"time.step"};
  const std::string message = error_of([&] { CaseFile::parse("", "c.toml", overrides); });
  EXPECT_NE(message.find("--set key=value"), std::string::npos) << message;
}

TEST(CaseFile, SyntaxErrorNamesTheLine) {
  const std::string message = error_of([] { CaseFile::parse("[a]\nb = = 2\n", "c.toml"); });
  EXPECT_NE(message.find("c.toml:2:"), std::string::npos) << message;
  EXPECT_NE(message.find("not valid TOML"), std::string::npos) << message;
}

TEST(CaseFile, MissingFileIsAnError) {
  const std::string message = error_of([] { CaseFile::load("/nonexistent/case.toml"); });
  EXPECT_NE(message.find("/nonexistent/case.toml"), std::string::npos) << message;
}

TEST(CaseFile, ArraysOfTablesAndVectors) {
  CaseFile c = CaseFile::parse(R"(
[[particles.release]]
positions = [[1, 0, 0], [0, 1, 0.5]]
velocity = "fluid"
[[particles.release]]
velocity = [0, 0, -1]
)",
                               "c.toml");
  ASSERT_EQ(c.table_count("particles.release"), 2u);
  const auto positions = c.vector3_list("particles.release[0].positions");
  ASSERT_EQ(positions.size(), 2u);
  EXPECT_DOUBLE_EQ(positions[1].z(), 0.5);
  EXPECT_EQ(c.kind("particles.release[0].velocity"), riley::io::ValueKind::text);
  EXPECT_EQ(c.text("particles.release[0].velocity"), "fluid");
  EXPECT_EQ(c.kind("particles.release[1].velocity"), riley::io::ValueKind::array);
  EXPECT_DOUBLE_EQ(c.vector3("particles.release[1].velocity").z(), -1.0);
  EXPECT_NO_THROW(c.reject_unknown_keys());
}

TEST(CaseFile, UnknownKeyInsideArrayOfTables) {
  CaseFile c = CaseFile::parse("[[particles.release]]\nvelocty = \"fluid\"\n", "c.toml");
  c.text("particles.release[0].velocity", "fluid");
  const std::string message = error_of([&] { c.reject_unknown_keys(); });
  EXPECT_NE(message.find("c.toml:2:1"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'particles.release[0].velocity'"), std::string::npos)
      << message;
}

TEST(CaseFile, ResolvedTextHasDefaultsAndReadsBack) {
  CaseFile c = CaseFile::parse("[fluid]\ndensity = 998.2\n", "c.toml");
  c.number("fluid.density", NumberRule::positive());
  c.number("fluid.viscosity", 1e-6, NumberRule::positive());
  c.flag("forces.added_mass", true);
  c.vector3("forces.gravity", riley::Vec3(0, 0, -9.81));
  const std::string text = c.resolved_text();
  CaseFile again = CaseFile::parse(text, "resolved.toml");
  EXPECT_DOUBLE_EQ(again.number("fluid.density", NumberRule::positive()), 998.2);
  EXPECT_DOUBLE_EQ(again.number("fluid.viscosity", NumberRule::positive()), 1e-6);
  EXPECT_TRUE(again.flag("forces.added_mass", false));
  EXPECT_DOUBLE_EQ(again.vector3("forces.gravity").z(), -9.81);
}

TEST(EditDistance, Basics) {
  EXPECT_EQ(riley::io::edit_distance("densty", "density"), 1u);
  EXPECT_EQ(riley::io::edit_distance("", "abc"), 3u);
  EXPECT_EQ(riley::io::edit_distance("kitten", "sitting"), 3u);
}

TEST(CaseFile, ResolvedTextUsesShortNumbersAndArrayOfTables) {
  CaseFile c = CaseFile::parse("[[particles.release]]\nvelocity = [0, 0, -1]\n", "c.toml");
  c.number("fluid.viscosity", 1e-6, NumberRule::positive());
  c.vector3("particles.release[0].velocity");
  c.number("particles.release[0].time", 0.0, NumberRule::non_negative());
  const std::string text = c.resolved_text();
  EXPECT_NE(text.find("viscosity = 1e-06"), std::string::npos) << text;
  EXPECT_NE(text.find("[[particles.release]]"), std::string::npos) << text;
  EXPECT_NE(text.find("velocity = [0.0, 0.0, -1.0]"), std::string::npos) << text;
}

TEST(CaseFile, MissingRequiredKeyPointsAtItsMisspelling) {
  CaseFile c = CaseFile::parse("[particles]\nradius = 1e-3\ndensty = 1500\n", "c.toml");
  const std::string message =
      error_of([&] { c.number("particles.density", NumberRule::positive(), "kg/m^3"); });
  EXPECT_NE(message.find("c.toml:3:1"), std::string::npos) << message;
  EXPECT_NE(message.find("'particles.densty'"), std::string::npos) << message;
  EXPECT_NE(message.find("missing required key 'particles.density'"), std::string::npos) << message;
}
