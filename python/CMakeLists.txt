# The `stereotrack` Python module (README "Python"): the package stereotrack/ (its __init__.py,
# type stubs and py.typed) around the extension _stereotrack, built over the same static
# libraries as the binary and laid out in build/python/ so that PYTHONPATH=build/python imports
# it straight from the build folder. Debian's own Python: its numpy, cv2, pytest and matplotlib
# are the ones the module and its tests run with (a pyenv or conda python earlier on PATH would
# not see them), so /usr/bin/python3 is chosen unless Python_EXECUTABLE is given.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(STEREOTRACK_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(package_dir ${STEREOTRACK_PYTHON_DIR}/stereotrack)

pybind11_add_module(_stereotrack MODULE NO_EXTRAS
  src/module.cc
  src/numpy_image.cc
  src/stereo_tracker.cc
  src/bind_core.cc
  src/bind_io.cc
  src/bind_calib.cc
  src/bind_rig_refine.cc
  src/bind_pen.cc
  src/bind_ball.cc
  src/bind_markerpen.cc
  src/bind_planes.cc
  src/bind_sim_eval.cc)
target_link_libraries(_stereotrack PRIVATE stereotrack_cli)
target_compile_options(_stereotrack PRIVATE ${STEREOTRACK_WARNINGS})
set_target_properties(_stereotrack PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The package's Python files beside the extension, copied on every build that changes them.
set(package_files __init__.py py.typed)
foreach(file IN LISTS package_files)
  add_custom_command(
    OUTPUT ${package_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/stereotrack/${file}
            ${package_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stereotrack/${file})
  list(APPEND package_outputs ${package_dir}/${file})
endforeach()
add_custom_target(stereotrack_python_package ALL DEPENDS ${package_outputs})
add_dependencies(_stereotrack stereotrack_python_package)
# The type stubs, from the built module's own signatures and docstrings.
add_custom_command(
  OUTPUT ${package_dir}/__init__.pyi
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${STEREOTRACK_PYTHON_DIR}
          ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/generate_stubs.py
          ${package_dir}/__init__.pyi
  DEPENDS _stereotrack ${CMAKE_CURRENT_SOURCE_DIR}/tools/generate_stubs.py
  COMMENT "Writing the stereotrack module's type stubs")
add_custom_target(stereotrack_python_stubs ALL DEPENDS ${package_dir}/__init__.pyi)

# pytest, one ctest per test file (so that ctest -j runs them side by side), with the module
# from the build folder, the binary (to compare with the command line) and the real data.
if(STEREOTRACK_BUILD_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS python_tests)
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${test_name} PROPERTIES
      LABELS python
      ENVIRONMENT "PYTHONPATH=${STEREOTRACK_PYTHON_DIR};STEREOTRACK_BINARY=$<TARGET_FILE:stereotrack>;STEREOTRACK_DATA_DIR=${STEREOTRACK_DATA_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
  endforeach()
endif()
