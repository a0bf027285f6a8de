cmake_minimum_required(VERSION 3.25)
project(stereotrack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Python module (python/) is a shared object over the same static libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STEREOTRACK_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(STEREOTRACK_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(STEREOTRACK_BUILD_PYTHON "Build the stereotrack Python module (python/)" ON)
option(STEREOTRACK_BUILD_FUZZ "Build the libFuzzer binaries (fuzz/; clang, the asan preset)" OFF)
set(STEREOTRACK_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Folder with the real reference data (tests skip when absent)")

# Every dependency comes from Debian's packages (scripts/install-deps); nothing is downloaded.
find_package(OpenCV 4.6 REQUIRED
             COMPONENTS core imgproc imgcodecs videoio calib3d features2d aruco highgui)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# expat checks XML and libyaml parses YAML before cv::FileStorage reads them
# (io/well_formed_xml.h, io/yaml_to_file_storage.h).
find_package(EXPAT REQUIRED)
# cairo draws the printable PDFs (viz/vector_sheet); Debian ships no CMake config for it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)

include(cmake/stereotrack_helpers.cmake)

if(STEREOTRACK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

add_subdirectory(src/stereotrack)
add_subdirectory(apps)
add_subdirectory(examples)
if(STEREOTRACK_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(STEREOTRACK_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(STEREOTRACK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
