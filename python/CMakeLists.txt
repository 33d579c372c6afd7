# The Python module `asbal`: the compiled part asbal._core (python/src, one file per area) and the
# pure-Python package (python/asbal). The build tree holds an importable package in
# ${PROJECT_BINARY_DIR}/python (PYTHONPATH=build/release/python); `cmake --install` puts it under
# ${CMAKE_INSTALL_PREFIX}/${ASBAL_PYTHON_INSTALL_DIR}.
#
# Debian's python3-* packages belong to /usr/bin/python3 (not to a pyenv or venv interpreter first on
# PATH), so that is the default interpreter.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python interpreter the module is built for")
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(ASBAL_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the package asbal, relative to the prefix")

file(GLOB _bind CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(asbal_python MODULE ${_bind})
set_target_properties(asbal_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/asbal)
target_link_libraries(asbal_python PRIVATE asbal asbal_options)

# The pure-Python sources, copied beside the compiled module (re-copied when they change).
file(GLOB _py CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/asbal ${CMAKE_CURRENT_SOURCE_DIR}/asbal/*.py)
foreach(f ${_py})
  configure_file(asbal/${f} ${PROJECT_BINARY_DIR}/python/asbal/${f} COPYONLY)
endforeach()

install(TARGETS asbal_python LIBRARY DESTINATION ${ASBAL_PYTHON_INSTALL_DIR}/asbal)
list(TRANSFORM _py PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/asbal/)
install(FILES ${_py} DESTINATION ${ASBAL_PYTHON_INSTALL_DIR}/asbal)

# pytest, one CTest test per file so that CTest can run them side by side.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
foreach(t ${_tests})
  get_filename_component(_name ${t} NAME_WE)
  add_test(NAME python_${_name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(python_${_name} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ASBAL_CLI=$<TARGET_FILE:asbal_cli>;ASBAL_SOURCE_DIR=${PROJECT_SOURCE_DIR};ASBAL_BUILD_DIR=${PROJECT_BINARY_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endforeach()

# `asbal sweep` runs this interpreter on the package beside the program (src/cli/sweep_cmd.cpp).
target_compile_definitions(asbal_cli PRIVATE ASBAL_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}"
  ASBAL_PYTHON_INSTALL_DIR="${ASBAL_PYTHON_INSTALL_DIR}")
