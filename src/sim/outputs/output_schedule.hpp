#pragma once
// When a series is written: every `every` steps (0: never by the count), at the extra steps of
// [output] times, and at the last step of the run.
#include <algorithm>
#include <vector>

namespace riley::sim {

struct OutputSchedule {
  long every = 0;
  std::vector<long> extra_steps;  // sorted

  bool due(long step, bool last) const {
    return last || (every > 0 && step % every == 0) ||
           std::binary_search(extra_steps.begin(), extra_steps.end(), step);
  }
};

}  // namespace riley::sim
