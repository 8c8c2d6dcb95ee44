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
option(CENTIBUG_INSTALL "Add the install rules (headers, libraries, CLI, CMake package)" ON)

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

include(GNUInstallDirs)

# Same scenario and seed must give a bit-identical trace in every build type, so no
# floating-point contraction into FMA. This is a usage requirement, not a warning: every
# library carries it PUBLIC, so the CLI, the tests, the Python module and any program built
# against the installed package (centibug::centibug) compile with it too.
set(CENTIBUG_DETERMINISM_OPTIONS -ffp-contract=off)
set(CENTIBUG_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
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

# One static library per module, so that a module builds and tests on its own. The sources
# are listed, not globbed: a new .cc file goes into its module's list below (configure warns
# about any src/**/*.cc that is in no list). Each library is exported as centibug::<module>
# (centibug_core -> centibug::core) and is position-independent, so that the Python module
# (a shared object) can link it.
set(CENTIBUG_MODULES "")
set(CENTIBUG_LISTED_SOURCES "")
function(centibug_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;GENERATED")
  list(TRANSFORM arg_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/ OUTPUT_VARIABLE sources)
  add_library(${name} STATIC ${sources} ${arg_GENERATED})
  string(REGEX REPLACE "^centibug_" "" export_name ${name})
  add_library(centibug::${export_name} ALIAS ${name})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
                                           EXPORT_NAME ${export_name})
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_compile_options(${name} PUBLIC ${CENTIBUG_DETERMINISM_OPTIONS}
                                 PRIVATE ${CENTIBUG_WARNINGS})
  set(CENTIBUG_MODULES ${CENTIBUG_MODULES} ${name} PARENT_SCOPE)
  set(CENTIBUG_LISTED_SOURCES ${CENTIBUG_LISTED_SOURCES} ${sources} PARENT_SCOPE)
endfunction()

centibug_module(centibug_core SOURCES
  core/bounds.cc core/distance.cc core/errors.cc core/hull.cc core/overlap.cc core/polygon.cc
  core/random.cc core/ray_cast.cc core/vec2.cc)
# The strict YAML reader (file:line:field errors) shared by every YAML input format.
centibug_module(centibug_yaml SOURCES yaml/strict_yaml.cc)
target_link_libraries(centibug_yaml PUBLIC centibug_core yaml-cpp)
centibug_module(centibug_world SOURCES
  world/movingai_map.cc world/occupancy_grid.cc world/pgm_image.cc world/ray_filter.cc
  world/ros_map.cc world/static_index.cc world/swept_contact.cc world/text_input.cc world/world.cc)
target_link_libraries(centibug_world PUBLIC centibug_core PRIVATE centibug_yaml yaml-cpp)
centibug_module(centibug_motion SOURCES
  motion/bounce.cc motion/constant_velocity.cc motion/crowd.cc motion/eth_tracks.cc
  motion/model_infos.cc motion/track_replay.cc motion/waypoints.cc)
target_link_libraries(centibug_motion PUBLIC centibug_world)
centibug_module(centibug_sensor SOURCES sensor/beam_faults.cc sensor/beam_table.cc sensor/range_sensor.cc
                sensor/self_occlusion.cc)
target_link_libraries(centibug_sensor PUBLIC centibug_world)
centibug_module(centibug_robot SOURCES
  robot/chain.cc robot/drive_on.cc robot/path.cc robot/rake.cc
  robot/rigid_hitch.cc robot/chain_trailer.cc robot/trailer.cc)
target_link_libraries(centibug_robot PUBLIC centibug_core)
centibug_module(centibug_planners SOURCES
  planners/alg1.cc planners/alg2.cc
  planners/boundary_registry.cc planners/bug1.cc planners/bug2.cc planners/bug_base.cc
  planners/bug_memory.cc planners/com.cc planners/wallfollow.cc
  planners/onebug.cc planners/leavebug.cc planners/common/leave_rule_bug.cc
  planners/turn_limits.cc
  planners/calibration.cc planners/cpb.cc planners/csb.cc planners/distbug.cc planners/kbug.cc
  planners/mcsb.cc planners/ocpb.cc planners/pointbug.cc
  planners/range_registry.cc planners/registry.cc planners/tangentbug.cc planners/visbug21.cc
  planners/dwa.cc planners/orca.cc planners/reactive_registry.cc
  planners/blindbug.cc planners/heading_bug_base.cc planners/ibug.cc
  planners/common/body_guard.cc planners/common/boundary_follow.cc planners/common/corridor.cc
  planners/common/decision_engine.cc planners/common/decision_moves.cc
  planners/common/enclosure.cc planners/common/exposure.cc planners/common/goal_signal.cc
  planners/common/obstacle_tracker.cc planners/common/own_body_filter.cc
  planners/common/own_path.cc
  planners/common/reactive.cc
  planners/common/point_memory.cc planners/common/scan_features.cc
  planners/common/scan_filter.cc planners/common/scan_localizer.cc planners/common/steering.cc
  planners/common/sub_goals.cc planners/common/sudden_point_bug.cc
  planners/common/trailer_sweep.cc
  planners/common/virtual_obstacle.cc)
target_link_libraries(centibug_planners PUBLIC centibug_sensor centibug_robot PRIVATE fmt::fmt)
centibug_module(centibug_sim SOURCES
  sim/odometry_drift.cc sim/outcome.cc sim/simulator.cc sim/trace_hash.cc)
target_link_libraries(centibug_sim PUBLIC centibug_planners centibug_sensor centibug_robot)
centibug_module(centibug_scenario SOURCES
  scenario/build.cc scenario/check_placement.cc scenario/load.cc scenario/parse_crowd.cc
  scenario/parse_moving.cc scenario/parse_robot.cc scenario/parse_task.cc
  scenario/parse_world.cc scenario/ranges.cc scenario/resolve_path.cc
  GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scenario.cc)
target_link_libraries(centibug_scenario PUBLIC centibug_sim centibug_motion centibug_yaml PRIVATE yaml-cpp)
centibug_module(centibug_output SOURCES
  output/compare_svg.cc output/metrics.cc output/player_assets.cc output/player_data.cc
  output/player_html.cc output/render_common.cc output/result_json.cc output/snapshots_svg.cc
  output/svg_world.cc output/svg_writer.cc output/trace_csv.cc output/write_outputs.cc)
target_link_libraries(centibug_output PUBLIC centibug_scenario PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
# The optimal reference (visibility graph, any-angle and octile grid search): full knowledge
# of the static world, used only to score planners, never by them.
centibug_module(centibug_reference SOURCES
  reference/clearance.cc reference/disc_search.cc reference/grid_astar.cc reference/movingai_scen.cc
  reference/octile_search.cc reference/optimal_path.cc)
target_link_libraries(centibug_reference PUBLIC centibug_scenario)
# Batch benchmarks: suites, the world generator, the parallel runner, CSV and summaries.
centibug_module(centibug_bench SOURCES
  bench/generate_common.cc bench/generate_indoor.cc bench/generate_mazes.cc
  bench/generate_rects.cc bench/generate_traps.cc bench/generators.cc bench/results.cc
  bench/run_traces.cc bench/runner.cc bench/suite_load.cc bench/suite_movingai.cc
  bench/summary.cc bench/summary_crowd.cc bench/variants.cc)
target_link_libraries(centibug_bench PUBLIC centibug_output centibug_reference PRIVATE yaml-cpp
                      nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)

# A forgotten file would only show up as link errors elsewhere: name it at configure time.
# (This glob checks the lists above; it adds no sources.)
file(GLOB_RECURSE centibug_all_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
list(REMOVE_ITEM centibug_all_sources ${CENTIBUG_LISTED_SOURCES})
if(centibug_all_sources)
  list(TRANSFORM centibug_all_sources REPLACE "^${CMAKE_CURRENT_SOURCE_DIR}/" "")
  list(JOIN centibug_all_sources ", " centibug_unlisted)
  message(WARNING "In no library's source list in CMakeLists.txt (add them to their module's "
                  "centibug_module(... SOURCES ...)): ${centibug_unlisted}")
endif()

# The one target to link: every module. Installed and exported as centibug::centibug.
add_library(centibug INTERFACE)
add_library(centibug::centibug ALIAS centibug)
target_link_libraries(centibug INTERFACE centibug_bench centibug_reference centibug_output centibug_scenario centibug_sim
                      centibug_planners centibug_sensor centibug_robot centibug_motion
                      centibug_world centibug_yaml centibug_core)

# The CLI: target centibug_cli, binary `centibug`. One file per subcommand.
add_executable(centibug_cli
  apps/centibug/bench_command.cc apps/centibug/compare_command.cc apps/centibug/data_dir.cc
  apps/centibug/list_command.cc apps/centibug/main.cc apps/centibug/optimal_command.cc
  apps/centibug/run_command.cc apps/centibug/validate_command.cc)
set_target_properties(centibug_cli PROPERTIES OUTPUT_NAME centibug)
target_link_libraries(centibug_cli PRIVATE centibug CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(centibug_cli PRIVATE ${CENTIBUG_WARNINGS})
target_compile_definitions(centibug_cli PRIVATE CENTIBUG_VERSION="${PROJECT_VERSION}")

# `cmake --install BUILD --prefix P`: headers, the static libraries, the CLI and the CMake
# package (find_package(centibug) -> centibug::centibug); see docs/embedding.md.
if(CENTIBUG_INSTALL)
  include(CMakePackageConfigHelpers)
  set(CENTIBUG_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/centibug)
  install(DIRECTORY include/centibug DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.h")
  install(TARGETS ${CENTIBUG_MODULES} centibug EXPORT centibugTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS centibug_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT centibugTargets NAMESPACE centibug:: DESTINATION ${CENTIBUG_INSTALL_CMAKEDIR})
  configure_package_config_file(cmake/centibugConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/centibugConfig.cmake
    INSTALL_DESTINATION ${CENTIBUG_INSTALL_CMAKEDIR})
  # 0.x: a new minor version may change the API, so only the same major.minor is accepted.
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/centibugConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/centibugConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/centibugConfigVersion.cmake
          DESTINATION ${CENTIBUG_INSTALL_CMAKEDIR})
endif()

# Tests stay globbed: each tests/*_test.cc is its own executable, and a test file that no
# list names would silently not run.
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
  # Under the sanitizers the conformance table runs its cheaper rows (tests/conformance_test.cc).
  if(CENTIBUG_SANITIZE AND TARGET conformance_test)
    target_compile_definitions(conformance_test PRIVATE CENTIBUG_SANITIZED=1)
  endif()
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

# Python bindings (pybind11, for Debian's /usr/bin/python3): see python/README.md.
option(CENTIBUG_PYTHON "Build the Python module (needs pybind11-dev and python3-numpy)" ON)
if(CENTIBUG_PYTHON)
  add_subdirectory(python)
endif()

# libFuzzer targets (clang only): see docs/fuzzing.md.
option(CENTIBUG_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(CENTIBUG_FUZZ)
  add_subdirectory(fuzz)
endif()
