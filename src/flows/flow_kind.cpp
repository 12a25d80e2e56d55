#include "flows/flow_kind.hpp"

namespace riley::flows {

static_assert(std::variant_size_v<FlowParameters> == AnalyticFlows::size);

FlowKind kind_of(const FlowParameters& parameters) {
  return std::visit([](const auto& p) { return FlowKind::of<std::decay_t<decltype(p)>>(); },
                    parameters);
}

FlowParameters default_parameters(FlowKind kind) {
  return kind.visit([](auto defaults) -> FlowParameters { return defaults; });
}

std::unique_ptr<FlowField> make_flow(const FlowParameters& parameters) {
  return std::visit(
      [](const auto& p) -> std::unique_ptr<FlowField> {
        return std::make_unique<typename std::decay_t<decltype(p)>::Flow>(p);
      },
      parameters);
}

FlowParameters read_flow_parameters(FlowKind kind, core::CaseReader& c,
                                    const FlowContext& context) {
  return kind.visit(
      [&](auto model) -> FlowParameters { return decltype(model)::read(c, context); });
}

std::vector<core::KeySpec> flow_parameter_keys() {
  std::vector<core::KeySpec> keys;
  AnalyticFlows::for_each([&](auto model) {
    for (core::KeySpec& k : decltype(model)::keys()) keys.push_back(std::move(k));
  });
  return keys;
}

}  // namespace riley::flows
