# Variational implicit surfaces (seed §4.2): the thin-plate fit, greedy centre selection, and the
# polygonizer, and the remeshing of its output on the implicit (OpenMesh, behind src/remesher.h only).
inkshape_core_folder(implicit
  SOURCES src/variational_implicit.cpp src/growing_fit.cpp src/centre_selection.cpp src/polygonizer.cpp src/implicit_remeshing.cpp
    src/remesher_edge_operations.cpp
  PUBLIC inkshape::core_geometry
  PRIVATE Threads::Threads OpenMeshCore)
