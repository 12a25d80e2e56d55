# DEM: contact laws, neighbour search, walls, the contact model (an ExternalForces of the particle
# engine), the velocity-Verlet integrator, impacts, fluxes and wear (thesis App. A).
find_package(HDF5 REQUIRED COMPONENTS C)
riley_add_module(dem
  SOURCES materials.cpp restitution_damping.cpp hertz_theory.cpp contact_law.cpp walls.cpp
          triangle_surface.cpp displacement_tracker.cpp neighbour_list.cpp
          wall_neighbour_list.cpp impacts.cpp contact_model.cpp
          velocity_verlet.cpp flux_surface.cpp dem_output.cpp contact_laws/linear_spring.cpp
  DEPENDS riley_core riley_io riley_particles riley_mesh OpenMP::OpenMP_CXX fmt::fmt HDF5::HDF5)
