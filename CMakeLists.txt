cmake_minimum_required(VERSION 3.25)
project(inkshape VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(INKSHAPE_WERROR "Treat warnings as errors" OFF)
option(INKSHAPE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(INKSHAPE_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench" ON)
option(INKSHAPE_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

add_library(inkshape_warnings INTERFACE)
target_compile_options(inkshape_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(INKSHAPE_WERROR)
  target_compile_options(inkshape_warnings INTERFACE -Werror)
endif()

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  # The firmware build (cmake --preset firmware): only the freestanding tablet side, for its board.
  add_subdirectory(device-proto)
  add_subdirectory(device-proto/board)
  return()
endif()

find_package(PkgConfig REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp 0.6 REQUIRED)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(LIBEVDEV REQUIRED IMPORTED_TARGET libevdev)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(TinyGLTF REQUIRED)

if(INKSHAPE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "INKSHAPE_BUILD_FUZZERS needs clang (use the `fuzz` preset)")
  endif()
  # Coverage instrumentation and sanitizers for every library the fuzz targets link.
  # UBSan does not recover, so undefined behaviour anywhere stops the run and keeps its input.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the programs find their bundled data (quirks, traces) when run from the build tree.
set(INKSHAPE_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_subdirectory(util)
add_subdirectory(protocol)
add_subdirectory(device-proto)
if(INKSHAPE_BUILD_TESTS)
  include(device-proto/board/firmware_image.cmake)
endif()
add_subdirectory(core)
add_subdirectory(host)
add_subdirectory(viewer)
add_subdirectory(tools/replay)
add_subdirectory(tools/inkshape)
add_subdirectory(tools/cusp_table)

if(INKSHAPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets: libFuzzer programs with the fuzz preset, corpus-replay tests otherwise.
if(INKSHAPE_BUILD_FUZZERS OR INKSHAPE_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()

# The bundled device quirks, where the programs look for them next to themselves.
install(DIRECTORY data/quirks DESTINATION share/inkshape)
