# Variational implicit surfaces (seed §4.2): the thin-plate fit, greedy centre selection, and the
# polygonizer.
inkshape_core_folder(implicit
  SOURCES src/variational_implicit.cpp src/centre_selection.cpp src/polygonizer.cpp
  PUBLIC inkshape::core_geometry
  PRIVATE Threads::Threads)
