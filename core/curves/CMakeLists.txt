# Multi-view curves and generalized cylinders (seed chapter 5): epipolar redrawing of 3D curves,
# Bishop frames, star-shaped cross-sections and the cylinder's mesh. The cylinder becomes a blob in
# scene/ (curves does not see the implicit surfaces).
inkshape_core_folder(curves
  SOURCES src/bishop_frames.cpp src/epipolar_lines.cpp src/redraw.cpp src/redraw_alignment.cpp src/redraw_confidence.cpp src/sight_line_depths.cpp src/cross_section.cpp
          src/generalized_cylinder.cpp src/curve_edits.cpp
  PUBLIC inkshape::core_geometry)
