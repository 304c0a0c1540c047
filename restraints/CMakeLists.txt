# restraints/: belts (sliding webbing, retractors, pretensioners, load limiters), the chest
# they load and airbags (control-volume gas in an unfolding ellipsoid), as force elements on
# the engine's body state.
add_library(occsim_restraints
  airbag.cpp
  airbag_gas.cpp
  airbag_shape.cpp
  belt.cpp
  grip.cpp
  impactor.cpp
  retractor.cpp
  soft_tissue.cpp
  webbing_material.cpp
)
target_include_directories(occsim_restraints PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_restraints PUBLIC occsim_engine Eigen3::Eigen PRIVATE occsim_warnings)
