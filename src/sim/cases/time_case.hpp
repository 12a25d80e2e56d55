#pragma once
// [time]: the time axis of a run (keys declared in io/run_keys.hpp).
#include "io/case_file.hpp"

namespace riley::sim {

struct TimeAxis {
  double start = 0;     // s
  double end = 0;       // s
  double step = 0;      // s
  long step_count = 0;  // ⌈(end − start)/step⌉
};

// Reads time.start, time.end and time.step; refuses end ≤ start and more steps than a run can
// take (the count is checked before anything is allocated).
TimeAxis read_time_axis(io::CaseFile& c);

}  // namespace riley::sim
