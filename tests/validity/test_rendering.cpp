// The text (one screen) and JSON renderings of the report.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "validity/json_writer.hpp"
#include "validity/report.hpp"
#include "validity_test_cases.hpp"

namespace riley::validity {
namespace {

// A strict recursive-descent JSON (RFC 8259) syntax checker: true if `text` is one JSON value.
class JsonChecker {
 public:
  explicit JsonChecker(const std::string& text) : s_(text) {}
  bool valid() {
    skip();
    if (!value()) return false;
    skip();
    return i_ == s_.size();
  }

 private:
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }
  bool string() {
    if (s_[i_] != '"') return false;
    for (++i_; i_ < s_.size(); ++i_) {
      const auto c = static_cast<unsigned char>(s_[i_]);
      if (c < 0x20) return false;
      if (c == '\\') {
        ++i_;
        if (i_ >= s_.size()) return false;
        if (s_[i_] == 'u') {
          for (int k = 0; k < 4; ++k) {
            if (++i_ >= s_.size() || !std::isxdigit(static_cast<unsigned char>(s_[i_]))) {
              return false;
            }
          }
        } else if (std::string("\"\\/bfnrt").find(s_[i_]) == std::string::npos) {
          return false;
        }
      } else if (c == '"') {
        ++i_;
        return true;
      }
    }
    return false;
  }
  bool digits() {
    const std::size_t start = i_;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
    return i_ > start;
  }
  bool number() {
    if (s_[i_] == '-') ++i_;
    if (i_ < s_.size() && s_[i_] == '0') {
      ++i_;
    } else if (!digits()) {
      return false;
    }
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      if (!digits()) return false;
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      ++i_;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
      if (!digits()) return false;
    }
    return true;
  }
  template <class Element>
  bool sequence(char open, char close, Element element) {
    if (s_[i_] != open) return false;
    ++i_;
    skip();
    if (i_ < s_.size() && s_[i_] == close) {
      ++i_;
      return true;
    }
    while (true) {
      skip();
      if (!element()) return false;
      skip();
      if (i_ >= s_.size()) return false;
      if (s_[i_] == close) {
        ++i_;
        return true;
      }
      if (s_[i_] != ',') return false;
      ++i_;
    }
  }
  bool value() {
    if (i_ >= s_.size()) return false;
    switch (s_[i_]) {
      case '{':
        return sequence('{', '}', [&] {
          if (!string()) return false;
          skip();
          if (i_ >= s_.size() || s_[i_] != ':') return false;
          ++i_;
          skip();
          return value();
        });
      case '[':
        return sequence('[', ']', [&] { return value(); });
      case '"':
        return string();
      case 't':
        return literal("true");
      case 'f':
        return literal("false");
      case 'n':
        return literal("null");
      default:
        return number();
    }
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

TEST(JsonChecker, AcceptsAndRejects) {  // the checker itself can fail
  EXPECT_TRUE(JsonChecker(R"({"a":[1,-0.5,2e-06,true,null,"x\"y"]})").valid());
  EXPECT_FALSE(JsonChecker(R"({"a":[1,2,]})").valid());
  EXPECT_FALSE(JsonChecker(R"({"a":inf})").valid());
  EXPECT_FALSE(JsonChecker(R"({"a":1} x)").valid());
  EXPECT_FALSE(JsonChecker("\"tab\there\"").valid());
}

TEST(JsonWriter, EscapesAndNonFiniteNumbers) {
  JsonWriter w;
  w.begin_object();
  w.field("text", "quote \" backslash \\ newline \n");
  w.field("infinite", std::numeric_limits<double>::infinity());
  w.field("missing", std::optional<double>());
  w.field("small", 1e-6);
  w.key("list");
  w.begin_array();
  w.value(1.5);
  w.value(false);
  w.end_array();
  w.end_object();
  EXPECT_EQ(w.text(), R"({"text":"quote \" backslash \\ newline \n","infinite":null,)"
                      R"("missing":null,"small":1e-06,"list":[1.5,false]})");
  EXPECT_TRUE(JsonChecker(w.text()).valid());
}

TEST(RenderJson, ValidAndComplete) {
  for (const Input& in : {test::candelier_vortex(), test::marine_rain_cellular_flow(),
                          test::copper_particle_in_air(), test::small_sand_grain_in_water()}) {
    const Report r = assess(in);
    const std::string json = render_json(r);
    EXPECT_TRUE(JsonChecker(json).valid()) << json;
    for (const ForceVerdict& v : r.verdicts) {
      EXPECT_NE(json.find(fmt::format("\"force\":\"{}\"", force_name(v.force))), std::string::npos);
    }
    for (const Criterion& c : r.criteria) {
      EXPECT_NE(json.find(fmt::format("\"id\":\"{}\"", criterion_key(c.id))), std::string::npos);
    }
  }
  const std::string marine = render_json(assess(test::marine_rain_cellular_flow()));
  EXPECT_NE(marine.find(R"("force":"history","enabled":true,"model":"basset")"), std::string::npos);
  EXPECT_NE(marine.find(R"("importance":"needed","validity":"fails")"), std::string::npos);
  const std::string both = render_json(
      std::vector<Report>{assess(test::candelier_vortex()), assess(test::candelier_vortex())});
  EXPECT_TRUE(JsonChecker(both).valid());
}

TEST(RenderText, OneScreen) {
  for (const Input& in : {test::candelier_vortex(), test::marine_rain_cellular_flow(),
                          test::copper_particle_in_air(), test::small_sand_grain_in_water()}) {
    const std::string text = render_text(assess(in));
    std::istringstream lines(text);
    std::string line;
    int count = 0;
    while (std::getline(lines, line)) {
      ++count;
      EXPECT_LE(line.size(), 110u) << line;
    }
    EXPECT_LE(count, 34) << text;
    EXPECT_NE(text.find("history"), std::string::npos);
  }
  const std::string marine = render_text(assess(test::marine_rain_cellular_flow()));
  EXPECT_NE(marine.find("outside the model's validity"), std::string::npos);
  EXPECT_NE(marine.find("Re_p < 0.01"), std::string::npos);
}

}  // namespace
}  // namespace riley::validity
