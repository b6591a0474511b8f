# Planar and mesh geometry shared by the systems: polylines, Bezier curves, meshes and their
# topology, silhouettes and contour generators.
inkshape_core_folder(geometry
  SOURCES src/bezier.cpp src/contour_generator.cpp src/mesh.cpp src/mesh_topology.cpp src/polyline.cpp src/silhouette.cpp
  PUBLIC inkshape::core_sketch)
