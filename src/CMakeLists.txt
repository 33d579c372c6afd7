# The library asbal is built from components, each an object library with its own sources:
#   rheology  (stands alone: viscoelastic elements, binder characterisation)
#   plot      (cairo line plots: PNG, SVG, PostScript)
#   dem       (the discrete-element engine; uses rheology for the Burgers element)
#   deck      (the ASBAL input-deck interpreter and the run outputs)
#   validation (the dissertation's numerical experiments re-run and reported)
#   lab       (the virtual laboratory: mix design, specimens; uses dem)
#   freq      (the specimen's linear response in the frequency domain; uses dem)
# Each component's tests link only what that component needs.
function(asbal_component name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT _src)  # a component not yet written
    set(_src ${PROJECT_BINARY_DIR}/empty_${name}.cpp)
    file(WRITE ${_src} "namespace asbal {}\n")
  endif()
  add_library(asbal_${name} OBJECT ${_src})
  target_include_directories(asbal_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(asbal_${name} PUBLIC asbal_options fmt::fmt Eigen3::Eigen ${ARGN})
  target_link_libraries(asbal_${name} PRIVATE asbal_numerics)
endfunction()

asbal_component(rheology NLopt::nlopt nlohmann_json::nlohmann_json)
asbal_component(plot PkgConfig::CAIRO)
asbal_component(dem asbal_rheology OpenMP::OpenMP_CXX)
# The vectorised contact law and motion must round as the scalar ones, and the frequency domain's row
# kernels alike in every clone (no fused multiply-adds); errno and FP traps are not used, which lets
# their selections vectorise.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/dem/elastic_lanes.cpp ${CMAKE_CURRENT_SOURCE_DIR}/dem/motion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/freq/row_kernels.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")
asbal_component(deck asbal_dem asbal_plot nlohmann_json::nlohmann_json)
asbal_component(validation asbal_deck asbal_rheology asbal_plot)
asbal_component(lab asbal_dem asbal_deck nlohmann_json::nlohmann_json)
asbal_component(freq asbal_dem asbal_cholmod)

add_library(asbal STATIC)
target_link_libraries(asbal PUBLIC asbal_rheology asbal_plot asbal_dem asbal_deck asbal_validation asbal_lab asbal_freq)

file(GLOB _cli CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(asbal_cli ${_cli})
set_target_properties(asbal_cli PROPERTIES OUTPUT_NAME asbal RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(asbal_cli PRIVATE asbal CLI11::CLI11 nlohmann_json::nlohmann_json)
