cmake_minimum_required(VERSION 3.20)
project(ladderflow VERSION 0.1.0 LANGUAGES C CXX)

# One set of flags for the core and every plugin: a plugin built otherwise
# may disagree with the core on the layout of the types it is handed.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags" FORCE)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# No fused multiply-adds the source does not ask for: a build for a
# processor with FMA (-march=native) then gives the same bits as the
# generic one, and the SIMD loops the same sums as their scalar ones.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# The plugin folder lies beside the framework library, in the build tree
# and in an install alike (PluginRegistry::default_search_dirs).
set(LADDERFLOW_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/ladderflow/plugins)
set(LADDERFLOW_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/ladderflow/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

option(LADDERFLOW_BUILD_TESTS "Build the test suite" ON)
option(LADDERFLOW_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(LADDERFLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LADDERFLOW_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
include(cmake/Sanitizers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(framework)
include(cmake/LadderflowPlugin.cmake)
add_subdirectory(plugins)
add_subdirectory(apps)

if(LADDERFLOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LADDERFLOW_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(LADDERFLOW_FUZZ)
  add_subdirectory(fuzz)
endif()

include(cmake/Install.cmake)
