add_library(inkshape_core
  src/sketch_json.cpp
  src/json_stroke.cpp
  src/session_json.cpp
  src/mesh.cpp
  src/variational_implicit.cpp
  src/polygonizer.cpp
  src/inflation.cpp
  src/blob.cpp
  src/silhouette.cpp
  src/scene.cpp
  src/hierarchy.cpp
  src/part_motion.cpp
  src/symmetrize.cpp
  src/scene_export.cpp
  src/mesh/openmesh_export.cpp
  src/centre_selection.cpp
  src/merged_part.cpp
  src/merge.cpp
  src/guided_merge.cpp
  src/stroke_projection.cpp
  src/oversketch.cpp
  src/session.cpp
  src/picking.cpp
  src/contour_junctions.cpp
  src/completion_energy.cpp
  src/hidden_cusp_table.cpp
  src/hidden_contour.cpp
  src/pairing_search.cpp
  src/labeled_drawing.cpp
  src/huffman_validator.cpp
  src/completability.cpp
  src/figural_completion.cpp)
add_library(inkshape::core ALIAS inkshape_core)
target_include_directories(inkshape_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# The hidden-cusp table (core/data, made by tools/cusp_table) is compiled in as an initializer.
target_include_directories(inkshape_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/data)
target_link_libraries(inkshape_core PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:inkshape_warnings> nlohmann_json::nlohmann_json OpenMeshCore TinyGLTF::TinyGLTF)
set_target_properties(inkshape_core PROPERTIES OUTPUT_NAME inkshape_core EXPORT_NAME core)
# Field evaluation is the hot loop: let sqrt vectorize (no errno).
target_compile_options(inkshape_core PRIVATE -fno-math-errno -fopenmp-simd)

# Embedding (kiosks): `cmake --install` ships the core with its headers, a CMake package
# (find_package(inkshape) -> inkshape::core) and a pkg-config file (inkshape-core).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS inkshape_core EXPORT inkshapeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/inkshape DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT inkshapeTargets NAMESPACE inkshape:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/inkshape)
configure_package_config_file(inkshapeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/inkshapeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/inkshape)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/inkshapeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/inkshapeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/inkshapeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/inkshape)
configure_file(inkshape-core.pc.in ${CMAKE_CURRENT_BINARY_DIR}/inkshape-core.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/inkshape-core.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
