#include "sim/cases/time_case.hpp"

#include <fmt/format.h>

#include <cmath>

#include "io/run_keys.hpp"

namespace riley::sim {

TimeAxis read_time_axis(io::CaseFile& c) {
  TimeAxis t;
  t.start = c.get(io::time_start_key());
  t.end = c.get(io::time_end_key());
  t.step = c.get(io::time_step_key());
  if (t.end <= t.start) c.fail(io::time_end_key().key, "must be later than time.start");
  const double steps = (t.end - t.start) / t.step;
  if (steps > 1e10) {
    c.fail(io::time_step_key().key, fmt::format("{:.3g} steps is too many (at most 1e10)", steps));
  }
  t.step_count = static_cast<long>(std::ceil(steps - 1e-9));
  return t;
}

}  // namespace riley::sim
