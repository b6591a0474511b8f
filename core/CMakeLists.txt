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
  src/picking.cpp)
add_library(inkshape::core ALIAS inkshape_core)
target_include_directories(inkshape_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(inkshape_core PUBLIC Eigen3::Eigen
  PRIVATE inkshape_warnings nlohmann_json::nlohmann_json OpenMeshCore TinyGLTF::TinyGLTF)
# Field evaluation is the hot loop: let sqrt vectorize (no errno).
target_compile_options(inkshape_core PRIVATE -fno-math-errno -fopenmp-simd)
