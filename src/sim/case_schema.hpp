#pragma once
// The case schema: every key a run type reads, declared once by the module that reads it
// (core/case_keys.hpp) and collected here in groups, one table of the reference each.
//
//   riley keys [--format markdown|json] [RUN_TYPE]   prints them (app/keys_command.cpp)
//   docs/case-reference*.md                          hold the generated tables; a test fails when
//                                                    they differ (tests/sim/test_case_schema.cpp)
//   reject_unused_keys(c, run_type)                  refuses, before any output, a key the run did
//                                                    not read: unknown (with a suggestion), one
//                                                    another run type reads ("has no effect in a
//                                                    ... run"), or one of this run type that this
//                                                    case does not use (with the key's doc)
#include <string>
#include <string_view>
#include <vector>

#include "core/case_keys.hpp"
#include "io/case_file.hpp"
#include "sim/run_type_registry.hpp"

namespace riley::sim {

// The groups every run type reads: simulation.type and output.directory, [time], and the
// fluid's density and viscosity.
const core::KeyGroup& run_key_group();
const core::KeyGroup& time_key_group();
const core::KeyGroup& fluid_properties_key_group();
// [fluid.flow]: the type and every flow's parameters (flows/flow_kind.hpp).
const core::KeyGroup& analytic_flow_key_group();

// The groups of a run type: the common ones, then its own.
std::vector<const core::KeyGroup*> key_groups(const RunType& type);
// Every group of every run type, each once, in the order of the run types.
std::vector<const core::KeyGroup*> all_key_groups();
// The run types whose groups hold `group`.
std::vector<std::string_view> run_types_of(const core::KeyGroup& group);

// After a run type has read the case: refuses the keys it did not read (see above) with
// core::InputError at the first one's line; throws std::logic_error when the run type read a
// key it does not declare (a developer's error, caught by the tests of every run type).
void reject_unused_keys(const io::CaseFile& c, const RunType& type);

// The reference tables: every group as a markdown table (heading, then key | type | unit |
// default | meaning), or only `group`.
std::string keys_markdown(const std::vector<const core::KeyGroup*>& groups);
std::string group_markdown(const core::KeyGroup& group);
// JSON: an array of {"key", "type", "unit", "default", "rule", "doc", "group", "run_types"}.
std::string keys_json(const std::vector<const core::KeyGroup*>& groups);

}  // namespace riley::sim
