#include "sim/run_type_registry.hpp"

namespace riley::sim {

const std::vector<RunType>& run_types() {
  static const std::vector<RunType> registry{
      particles_run_type(),  // the default
      fluid_run_type(),     dem_run_type(), frozen_flow_run_type(), coupled_run_type(),
  };
  return registry;
}

const RunType* find_run_type(std::string_view name) {
  for (const RunType& type : run_types()) {
    if (type.name == name) return &type;
  }
  return nullptr;
}

}  // namespace riley::sim
