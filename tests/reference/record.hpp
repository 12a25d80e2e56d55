#pragma once
// Measured errors are recorded as test properties, so that the numbers quoted in
// docs/verification/reference.md can be reproduced with --gtest_output=json:<file>.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <algorithm>
#include <string>

namespace riley::reference::testing {

// The largest value seen; recorded as the property `name` when it goes out of scope.
class WorstError {
 public:
  explicit WorstError(std::string name) : name_(std::move(name)) {}
  ~WorstError() { ::testing::Test::RecordProperty(name_, fmt::format("{:.3g}", worst_)); }
  WorstError(const WorstError&) = delete;
  WorstError& operator=(const WorstError&) = delete;
  double operator()(double error) {
    worst_ = std::max(worst_, error);
    return error;
  }

 private:
  std::string name_;
  double worst_ = 0.0;
};

}  // namespace riley::reference::testing
