// Methods and test fields are chosen by name; unknown names are InputErrors that list the known
// ones.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "recovery/method.hpp"
#include "recovery/test_fields.hpp"

using namespace riley;
using namespace riley::recovery;

TEST(RecoveryNames, EveryMethodRoundTrips) {
  ASSERT_EQ(recovery_methods().size(), 4u);
  for (const MethodInfo& info : recovery_methods()) {
    EXPECT_EQ(parse_method(info.name), info.method);
    EXPECT_EQ(to_string(info.method), info.name);
  }
}

TEST(RecoveryNames, UnknownMethodListsTheKnownOnes) {
  try {
    parse_method("zz", "--method");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.where(), "--method");
    for (const char* name : {"standard", "l2", "ppr", "ffc"})
      EXPECT_NE(message.find(name), std::string::npos) << message;
  }
}

TEST(RecoveryNames, UnknownFieldIsAnInputError) {
  EXPECT_EQ(parse_test_field("sines"), TestField::sines);
  EXPECT_EQ(parse_test_field("ethier"), TestField::ethier_steinman);
  try {
    parse_test_field("taylor", "--field");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"sines\", \"ethier\""), std::string::npos) << e.what();
  }
}
