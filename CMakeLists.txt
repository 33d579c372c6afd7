cmake_minimum_required(VERSION 3.25)
project(asbal VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Debug builds run under AddressSanitizer and UndefinedBehaviorSanitizer.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(_asbal_sanitize_default ON)
else()
  set(_asbal_sanitize_default OFF)
endif()
option(ASBAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" ${_asbal_sanitize_default})
# The Python module (python/): off under the sanitizers, whose runtime a Python process does not load;
# the benchmarks too (their figures come from the release build).
if(ASBAL_SANITIZE)
  set(_asbal_python_default OFF)
else()
  set(_asbal_python_default ON)
endif()
option(ASBAL_BENCHMARKS "Build the Google Benchmark programs" ${_asbal_python_default})
option(ASBAL_PYTHON "Build the Python module asbal (pybind11) for Python3_EXECUTABLE" ${_asbal_python_default})

include(cmake/Warnings.cmake)
include(GNUInstallDirs)
if(ASBAL_PYTHON)
  # The module is a shared object: the library goes into it, so it is compiled position-independent
  # (without semantic interposition, which would keep GCC from inlining the library's own functions).
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  target_compile_options(asbal_options INTERFACE -fno-semantic-interposition)
endif()

find_package(CLI11 REQUIRED CONFIG)
find_package(fmt REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(NLopt REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# SuiteSparse's CHOLMOD (Debian ships no CMake package for it): the frequency-domain solver's real
# Cholesky factorisations; its supernodal kernels run in the BLAS (OpenBLAS, libopenblas-dev).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(asbal_cholmod INTERFACE)
target_include_directories(asbal_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(asbal_cholmod INTERFACE ${CHOLMOD_LIBRARY})
find_package(GTest REQUIRED)

enable_testing()
add_subdirectory(src)
add_subdirectory(tests)
if(ASBAL_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ASBAL_PYTHON)
  add_subdirectory(python)
endif()

install(TARGETS asbal_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
