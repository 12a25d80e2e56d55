#pragma once
// What every analytic flow declares (flows/flow_kind.hpp is the registry). A flow is chosen by
// its parameter struct, which holds its defaults and
//   static constexpr FlowInfo info{"name", "one-line doc"};      // [fluid.flow] type = "name"
//   using Flow = TheFlowClass;                                  // made by make_flow()
//   static std::vector<core::KeySpec> keys();                   // its [fluid.flow] keys
//   static Self read(core::CaseReader& c, const FlowContext&);  // them, from a case
// all in the flow's own files, plus its line in AnalyticFlows.
#include <string_view>

namespace riley::flows {

struct FlowInfo {
  std::string_view name;
  std::string_view doc;
};

// What a flow's parameters may take from the rest of the case.
struct FlowContext {
  double kinematic_viscosity = 0;  // ν (m²/s) of [fluid]: the decay of exact NS solutions
};

}  // namespace riley::flows
