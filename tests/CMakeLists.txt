include(GoogleTest)
# One test program per component; each links only the components it exercises (object libraries
# must be named directly: their objects do not pass on transitively).
function(asbal_test_suite name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(asbal_tests_${name} ${_src})
  target_link_libraries(asbal_tests_${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_include_directories(asbal_tests_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
  target_compile_definitions(asbal_tests_${name} PRIVATE
    ASBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ASBAL_CLI="$<TARGET_FILE:asbal_cli>")
  add_dependencies(asbal_tests_${name} asbal_cli)  # CLI tests run the program
  gtest_discover_tests(asbal_tests_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

asbal_test_suite(rheology asbal_rheology asbal_plot)
asbal_test_suite(dem asbal_dem asbal_rheology)
asbal_test_suite(deck asbal)
asbal_test_suite(validation asbal)
asbal_test_suite(lab asbal_lab asbal_deck asbal_plot asbal_dem asbal_rheology)
asbal_test_suite(freq asbal_freq asbal_dem asbal_rheology)
