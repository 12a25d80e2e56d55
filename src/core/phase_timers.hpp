#pragma once
// Wall time per named phase of a run ("fluid", "recovery", "particles", ...), accumulated over
// the steps, for the summary line. Phases keep the order in which they were first timed.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace riley::core {

class PhaseTimers {
 public:
  void add(std::string_view phase, double seconds) {
    for (auto& [name, total] : phases_) {
      if (name == phase) {
        total += seconds;
        return;
      }
    }
    phases_.emplace_back(std::string(phase), seconds);
  }
  // Seconds spent in `phase` (0 if it was never timed).
  double seconds(std::string_view phase) const {
    for (const auto& [name, total] : phases_) {
      if (name == phase) return total;
    }
    return 0.0;
  }
  const std::vector<std::pair<std::string, double>>& phases() const { return phases_; }

 private:
  std::vector<std::pair<std::string, double>> phases_;
};

}  // namespace riley::core
