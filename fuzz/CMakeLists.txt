# libFuzzer targets, one per reader plus scenario -> world -> 50 simulated steps
# (docs/fuzzing.md). Built by scripts/fuzz.sh:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCENTIBUG_FUZZ=ON -DCENTIBUG_SANITIZE=ON \
#     -DCENTIBUG_TESTS=OFF -DCENTIBUG_WERROR=OFF
# The libraries get -fsanitize=fuzzer-no-link (coverage only), the targets -fsanitize=fuzzer
# (libFuzzer's main). Without CENTIBUG_SANITIZE, ASan + UBSan are added here for the
# libraries and the targets only.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CENTIBUG_FUZZ needs clang (libFuzzer): configure with CXX=clang++, "
                      "got ${CMAKE_CXX_COMPILER_ID}")
endif()

set(CENTIBUG_FUZZ_SANITIZERS "")
if(NOT CENTIBUG_SANITIZE)
  set(CENTIBUG_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                               -fno-omit-frame-pointer)
endif()

# Coverage instrumentation for every centibug_* library behind the `centibug` target.
get_target_property(centibug_fuzz_libs centibug INTERFACE_LINK_LIBRARIES)
foreach(lib IN LISTS centibug_fuzz_libs)
  if(TARGET ${lib} AND lib MATCHES "^centibug_")
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${CENTIBUG_FUZZ_SANITIZERS})
  endif()
endforeach()

set(CENTIBUG_FUZZ_TARGETS scenario suite ros_map pgm movingai_map movingai_scen eth_tracks
                          runs_csv simulate)
foreach(target IN LISTS CENTIBUG_FUZZ_TARGETS)
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_link_libraries(${target}_fuzz PRIVATE centibug)
  target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer ${CENTIBUG_FUZZ_SANITIZERS})
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer ${CENTIBUG_FUZZ_SANITIZERS})
  target_compile_definitions(${target}_fuzz PRIVATE
    CENTIBUG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CENTIBUG_FUZZ_TARGET="${target}")
endforeach()
list(TRANSFORM CENTIBUG_FUZZ_TARGETS APPEND _fuzz OUTPUT_VARIABLE centibug_fuzz_executables)
add_custom_target(fuzz_all DEPENDS ${centibug_fuzz_executables})
