# Contour inflation (seed §3.5-3.7): panels, triangulation, Williams' paneling, embedding, inflation.
# CGAL stays in three files: planar_triangulation.cpp (2D meshing), self_intersections.cpp and
# surface_remeshing.cpp.
find_package(CGAL REQUIRED)
inkshape_core_folder(contour
  SOURCES src/planar_triangulation.cpp src/panels.cpp src/paneling.cpp src/embedding.cpp src/stack_order.cpp
          src/energy_inflation.cpp src/layer_offset.cpp src/component_tilt.cpp src/round_sections.cpp src/mass_spring_inflation.cpp src/self_intersections.cpp src/sheet_crossings.cpp
          src/surface_remeshing.cpp
          src/contour_surface.cpp src/control_points.cpp
  PUBLIC inkshape::core_completion
  PRIVATE CGAL::CGAL)
