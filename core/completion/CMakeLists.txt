# Figural completion of contour drawings (seed §3.4): junctions, hidden contours, labels.
inkshape_core_folder(completion
  SOURCES src/clean_stroke.cpp src/stroke_smoothing.cpp src/stroke_joins.cpp src/tee_snapping.cpp src/stroke_cleanup.cpp
          src/contour_junctions.cpp src/completion_energy.cpp src/hidden_cusp_table.cpp src/hidden_contour.cpp
          src/pairing_search.cpp src/labeled_drawing.cpp src/huffman_validator.cpp src/completability.cpp
          src/figural_completion.cpp
  PUBLIC inkshape::core_geometry)
# The hidden-cusp table (made by tools/cusp_table) is compiled in as an initializer.
target_include_directories(inkshape_core_completion PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/data)
