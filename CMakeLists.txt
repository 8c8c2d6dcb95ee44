cmake_minimum_required(VERSION 3.20)
project(centibug VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CENTIBUG_WERROR "Treat warnings as errors" ON)
option(CENTIBUG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CENTIBUG_TESTS "Build the tests" ON)
option(CENTIBUG_BENCHMARKS "Build the micro-benchmarks in bench/ (Google Benchmark, Box2D)" OFF)

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# Same scenario and seed must give a bit-identical trace in every build type, so no
# floating-point contraction into FMA.
set(CENTIBUG_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -ffp-contract=off)
# GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string at -O2 (GCC bug
# 105329); they are not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND CENTIBUG_WARNINGS -Wno-restrict)
endif()
if(CENTIBUG_WERROR)
  list(APPEND CENTIBUG_WARNINGS -Werror)
endif()
if(CENTIBUG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  # With the sanitizers' instrumentation GCC 12 reports false -Wmaybe-uninitialized inside
  # libstdc++ (std::function in std::regex); the sanitizers themselves check the real thing.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND CENTIBUG_WARNINGS -Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

# The built-in default scenario (the paper's Figure 12 reconstruction) is compiled into the
# library from scenarios/figure12.yaml.
set(CENTIBUG_DEFAULT_SCENARIO ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/figure12.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CENTIBUG_DEFAULT_SCENARIO})
file(READ ${CENTIBUG_DEFAULT_SCENARIO} CENTIBUG_DEFAULT_SCENARIO_TEXT)
configure_file(src/scenario/default_scenario.cc.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scenario.cc @ONLY)

# One static library per module, so that a module builds and tests on its own.
function(centibug_module name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cc)
  add_library(${name} STATIC ${sources} ${ARGN})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${CENTIBUG_WARNINGS})
endfunction()

centibug_module(centibug_core core)
# The strict YAML reader (file:line:field errors) shared by every YAML input format.
centibug_module(centibug_yaml yaml)
target_link_libraries(centibug_yaml PUBLIC centibug_core yaml-cpp)
centibug_module(centibug_world world)
target_link_libraries(centibug_world PUBLIC centibug_core PRIVATE centibug_yaml yaml-cpp)
centibug_module(centibug_motion motion)
target_link_libraries(centibug_motion PUBLIC centibug_world)
centibug_module(centibug_sensor sensor)
target_link_libraries(centibug_sensor PUBLIC centibug_world)
centibug_module(centibug_robot robot)
target_link_libraries(centibug_robot PUBLIC centibug_core)
centibug_module(centibug_planners planners)
target_link_libraries(centibug_planners PUBLIC centibug_sensor centibug_robot)
centibug_module(centibug_sim sim)
target_link_libraries(centibug_sim PUBLIC centibug_planners centibug_sensor centibug_robot)
centibug_module(centibug_scenario scenario ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scenario.cc)
target_link_libraries(centibug_scenario PUBLIC centibug_sim centibug_motion centibug_yaml PRIVATE yaml-cpp)
centibug_module(centibug_output output)
target_link_libraries(centibug_output PUBLIC centibug_scenario PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
# The optimal reference (visibility graph, any-angle and octile grid search): full knowledge
# of the static world, used only to score planners, never by them.
centibug_module(centibug_reference reference)
target_link_libraries(centibug_reference PUBLIC centibug_scenario)
# Batch benchmarks: suites, the world generator, the parallel runner, CSV and summaries.
centibug_module(centibug_bench bench)
target_link_libraries(centibug_bench PUBLIC centibug_output centibug_reference PRIVATE yaml-cpp
                      nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)

add_library(centibug INTERFACE)
target_link_libraries(centibug INTERFACE centibug_bench centibug_reference centibug_output centibug_scenario centibug_sim
                      centibug_planners centibug_sensor centibug_robot centibug_motion
                      centibug_world centibug_yaml centibug_core)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/centibug/*.cc)
add_executable(centibug_cli ${cli_sources})
set_target_properties(centibug_cli PROPERTIES OUTPUT_NAME centibug)
target_link_libraries(centibug_cli PRIVATE centibug CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(centibug_cli PRIVATE ${CENTIBUG_WARNINGS})
target_compile_definitions(centibug_cli PRIVATE CENTIBUG_VERSION="${PROJECT_VERSION}")

if(CENTIBUG_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Tests that read ../shared/data get it through CENTIBUG_DATA.
  get_filename_component(CENTIBUG_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared/data ABSOLUTE)
  if(DEFINED ENV{CENTIBUG_DATA})
    set(CENTIBUG_DATA_DIR $ENV{CENTIBUG_DATA})
  endif()
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cc)
  foreach(test_source ${test_sources})
    get_filename_component(test_name ${test_source} NAME_WE)
    add_executable(${test_name} ${test_source})
    target_link_libraries(${test_name} PRIVATE centibug GTest::gtest_main yaml-cpp
                          nlohmann_json::nlohmann_json)
    target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_compile_options(${test_name} PRIVATE ${CENTIBUG_WARNINGS})
    target_compile_definitions(${test_name} PRIVATE
      CENTIBUG_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      CENTIBUG_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
    gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "CENTIBUG_DATA=${CENTIBUG_DATA_DIR}")
  endforeach()
  # Tests that run the `centibug` binary need it built first.
  foreach(cli_test_name cli_test bench_cli_test hostile_cli_test)
    if(TARGET ${cli_test_name})
      add_dependencies(${cli_test_name} centibug_cli)
    endif()
  endforeach()
endif()

if(CENTIBUG_BENCHMARKS)
  add_subdirectory(bench)
endif()

# libFuzzer targets (clang only): see fuzz/README.md.
option(CENTIBUG_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(CENTIBUG_FUZZ)
  add_subdirectory(fuzz)
endif()
