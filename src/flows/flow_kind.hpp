#pragma once
// The analytic flows by name ([fluid.flow] type = "cellular"): the registry, one line per flow.
// A flow is registered by its parameter struct (flows/flow_info.hpp says what it declares): its
// name, doc, [fluid.flow] keys with their defaults, and the FlowField class make_flow() builds.
#include <memory>
#include <string_view>
#include <variant>
#include <vector>

#include "core/case_reader.hpp"
#include "core/model_registry.hpp"
#include "flows/abc_flow.hpp"
#include "flows/cellular_flow.hpp"
#include "flows/flow_field.hpp"
#include "flows/flow_info.hpp"
#include "flows/oscillating_flow.hpp"
#include "flows/solid_body_rotation.hpp"
#include "flows/taylor_green_flow.hpp"
#include "flows/uniform_flow.hpp"

namespace riley::flows {

using AnalyticFlows =
    core::ModelList<UniformFlowParameters,  // the default
                    SolidBodyRotationParameters, CellularFlowParameters, TaylorGreenParameters,
                    AbcFlowParameters, OscillatingFlowParameters>;
using FlowKind = core::ModelId<AnalyticFlows>;
inline constexpr const auto& flow_kind_names = AnalyticFlows::names;

// The parameters of any flow (alternatives in registry order).
using FlowParameters = AnalyticFlows::apply<std::variant>;

inline std::string_view flow_kind_name(FlowKind kind) {
  return kind.name();
}
// The flow called `name`; core::InputError listing the names otherwise.
inline FlowKind flow_kind_from_name(std::string_view name) {
  return FlowKind::named(name, "flow");
}
FlowKind kind_of(const FlowParameters& parameters);
FlowParameters default_parameters(FlowKind kind);
std::unique_ptr<FlowField> make_flow(const FlowParameters& parameters);

// The [fluid.flow] parameters of `kind` from a case (fluid.flow.type is read by the caller).
FlowParameters read_flow_parameters(FlowKind kind, core::CaseReader& c, const FlowContext& context);
// Every flow's [fluid.flow] keys, in registry order.
std::vector<core::KeySpec> flow_parameter_keys();

}  // namespace riley::flows
