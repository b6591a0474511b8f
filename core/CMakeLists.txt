# The inference core, one static library per system (docs/architecture.md, "Core"). Each folder
# sees only its own headers and those of the folders it links, so an include across the
# dependency rule fails to compile:
#   sketch <- geometry <- {implicit <- blobs | completion <- contour | curves} <- scene <- io
# inkshape::core is the umbrella that embedders link (find_package(inkshape), pkg-config).

include(GNUInstallDirs)

# Field evaluation is the hot loop: let sqrt vectorize (no errno). Every core folder compiles with
# these, and so does the precompiled header they share, which must match them.
set(INKSHAPE_CORE_OPTIONS -fno-math-errno -fopenmp-simd)

# The standard and Eigen headers most core files parse, precompiled once and reused by every core
# folder (docs/build_time.md). It holds no inkshape header, so the dependency rule stands. Contour
# compiles with CGAL's flags (-frounding-math, CGAL's macros), which a precompiled header must be
# built with: it makes its own.
set(INKSHAPE_CORE_PCH <Eigen/Core> <Eigen/Geometry> <algorithm> <array> <cmath> <cstddef> <cstdint>
  <functional> <limits> <map> <memory> <optional> <set> <string> <string_view> <utility> <vector>)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/core_pch.cpp CONTENT "// The core's precompiled header.\n")
add_library(inkshape_core_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/core_pch.cpp)
target_link_libraries(inkshape_core_pch PRIVATE inkshape_warnings Eigen3::Eigen)
set_target_properties(inkshape_core_pch PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(inkshape_core_pch PRIVATE ${INKSHAPE_CORE_OPTIONS})
target_precompile_headers(inkshape_core_pch PRIVATE ${INKSHAPE_CORE_PCH})

# inkshape_core_folder(NAME SOURCES ... [PUBLIC targets...] [PRIVATE targets...])
function(inkshape_core_folder name)
  cmake_parse_arguments(F "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target inkshape_core_${name})
  add_library(${target} STATIC ${F_SOURCES})
  add_library(inkshape::core_${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${F_PUBLIC} PRIVATE $<BUILD_INTERFACE:inkshape_warnings> ${F_PRIVATE})
  set_target_properties(${target} PROPERTIES EXPORT_NAME core_${name} POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE ${INKSHAPE_CORE_OPTIONS})
  if(name STREQUAL "contour")
    target_precompile_headers(${target} PRIVATE ${INKSHAPE_CORE_PCH})
  else()
    target_precompile_headers(${target} REUSE_FROM inkshape_core_pch)
  endif()
  install(TARGETS ${target} EXPORT inkshapeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/inkshape DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

add_subdirectory(sketch)
add_subdirectory(geometry)
add_subdirectory(implicit)
add_subdirectory(blobs)
add_subdirectory(completion)
add_subdirectory(contour)
add_subdirectory(curves)
add_subdirectory(scene)
add_subdirectory(io)

add_library(inkshape_core INTERFACE)
add_library(inkshape::core ALIAS inkshape_core)
target_link_libraries(inkshape_core INTERFACE inkshape::core_io inkshape::core_scene inkshape::core_contour)
set_target_properties(inkshape_core PROPERTIES EXPORT_NAME core)

# Embedding (kiosks): `cmake --install` ships the core with its headers, a CMake package
# (find_package(inkshape) -> inkshape::core) and a pkg-config file (inkshape-core).
include(CMakePackageConfigHelpers)
install(TARGETS inkshape_core EXPORT inkshapeTargets)
install(EXPORT inkshapeTargets NAMESPACE inkshape:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/inkshape)
configure_package_config_file(inkshapeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/inkshapeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/inkshape)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/inkshapeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/inkshapeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/inkshapeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/inkshape)
configure_file(inkshape-core.pc.in ${CMAKE_CURRENT_BINARY_DIR}/inkshape-core.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/inkshape-core.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
