#include "flows/flow_kind.hpp"

#include "flows/name_table.hpp"

namespace riley::flows {

static_assert(std::variant_size_v<FlowParameters> == flow_kind_names.size());

std::string_view flow_kind_name(FlowKind kind) {
  return name_of(kind, flow_kind_names);
}

FlowKind flow_kind_from_name(std::string_view name) {
  return enum_from_name<FlowKind>(name, flow_kind_names, "flow");
}

FlowKind kind_of(const FlowParameters& parameters) {
  return static_cast<FlowKind>(parameters.index());
}

FlowParameters default_parameters(FlowKind kind) {
  switch (kind) {
    case FlowKind::uniform:
      return UniformFlowParameters{};
    case FlowKind::solid_body_rotation:
      return SolidBodyRotationParameters{};
    case FlowKind::cellular:
      return CellularFlowParameters{};
    case FlowKind::taylor_green:
      return TaylorGreenParameters{};
    case FlowKind::abc:
      return AbcFlowParameters{};
    case FlowKind::oscillating:
      return OscillatingFlowParameters{};
  }
  return UniformFlowParameters{};
}

namespace {
struct FlowMaker {
  std::unique_ptr<FlowField> operator()(const UniformFlowParameters& p) const {
    return std::make_unique<UniformFlow>(p);
  }
  std::unique_ptr<FlowField> operator()(const SolidBodyRotationParameters& p) const {
    return std::make_unique<SolidBodyRotation>(p);
  }
  std::unique_ptr<FlowField> operator()(const CellularFlowParameters& p) const {
    return std::make_unique<CellularFlow>(p);
  }
  std::unique_ptr<FlowField> operator()(const TaylorGreenParameters& p) const {
    return std::make_unique<TaylorGreenFlow>(p);
  }
  std::unique_ptr<FlowField> operator()(const AbcFlowParameters& p) const {
    return std::make_unique<AbcFlow>(p);
  }
  std::unique_ptr<FlowField> operator()(const OscillatingFlowParameters& p) const {
    return std::make_unique<OscillatingFlow>(p);
  }
};
}  // namespace

std::unique_ptr<FlowField> make_flow(const FlowParameters& parameters) {
  return std::visit(FlowMaker{}, parameters);
}

}  // namespace riley::flows
