# The Python module `centibug` (pybind11) for Debian's /usr/bin/python3: the compiled part
# `centibug._core` and the pure-Python package around it, laid out together in
# <build>/python/centibug so that PYTHONPATH=<build>/python (or the .pth file that
# scripts/setup.sh installs) makes `import centibug` work.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # The first python3 on PATH may be another interpreter without Debian's numpy.
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "CENTIBUG_PYTHON needs pybind11 (Debian: apt-get install pybind11-dev "
                      "python3-numpy) or configure with -DCENTIBUG_PYTHON=OFF")
endif()

set(module_dir ${CMAKE_BINARY_DIR}/python/centibug)
pybind11_add_module(centibug_python
  src/module.cc
  src/convert.cc
  src/bind_scenario.cc
  src/bind_simulation.cc
  src/bind_planner.cc
  src/bind_bench.cc
  src/python_planner.cc)
set_target_properties(centibug_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${module_dir})
target_link_libraries(centibug_python PRIVATE centibug)
target_include_directories(centibug_python PRIVATE ${CMAKE_SOURCE_DIR}/src
                                                   ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(centibug_python PRIVATE ${CENTIBUG_WARNINGS})

# The pure-Python files next to the extension (copied at build time, so edits show up).
set(python_sources __init__.py plots.py env.py)
foreach(file ${python_sources})
  add_custom_command(
    OUTPUT ${module_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/centibug/${file}
            ${module_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/centibug/${file})
  list(APPEND python_outputs ${module_dir}/${file})
endforeach()
add_custom_target(centibug_python_files ALL DEPENDS ${python_outputs})
add_dependencies(centibug_python centibug_python_files)
