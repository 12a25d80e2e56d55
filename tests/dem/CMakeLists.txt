riley_add_test(test_dem_laws SOURCES test_restitution_damping.cpp
  DEPENDS riley_dem LABELS unit verification)
riley_add_test(test_dem_impacts SOURCES test_normal_impact.cpp test_oblique_impact.cpp
  DEPENDS riley_dem riley_flows LABELS verification)
riley_add_test(test_dem_granular SOURCES test_granular.cpp
  DEPENDS riley_dem LABELS verification)
riley_add_test(test_dem_search_walls SOURCES test_neighbours_walls.cpp test_wall_list.cpp
  DEPENDS riley_dem LABELS unit)
riley_add_test(test_dem_records SOURCES test_records.cpp
  DEPENDS riley_dem LABELS unit)
# `riley run` on examples/dem/restitution.toml and on bad input (needs the riley program).
riley_add_cli_test(test_dem_cli SOURCES test_dem_cli.cpp LABELS unit)
