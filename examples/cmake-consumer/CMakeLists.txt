# A program that uses an installed centibug (docs/embedding.md):
#   cmake --install build --prefix /opt/centibug
#   cmake -S examples/cmake-consumer -B consumer-build -DCMAKE_PREFIX_PATH=/opt/centibug
#   cmake --build consumer-build && consumer-build/run_scenario scenarios/u_trap.yaml
cmake_minimum_required(VERSION 3.20)
project(centibug_consumer LANGUAGES CXX)

find_package(centibug 0.1 REQUIRED)

add_executable(run_scenario main.cc)
# Brings the include path, C++20 and -ffp-contract=off (bit-identical traces) with it.
target_link_libraries(run_scenario PRIVATE centibug::centibug)
