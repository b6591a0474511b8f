# The scene of parts and its hierarchy, the parts of each system, and the modelling session.
inkshape_core_folder(scene
  SOURCES src/scene.cpp src/hierarchy.cpp src/part_motion.cpp src/picking.cpp src/symmetrize.cpp src/blob_parts.cpp
          src/contour_parts.cpp src/session_state.cpp src/scene_operations.cpp src/blob_operations.cpp src/contour_operations.cpp src/control_point_drag.cpp src/curve_parts.cpp src/curve_operations.cpp
          src/session.cpp src/silhouette_cache.cpp
  PUBLIC inkshape::core_blobs inkshape::core_contour inkshape::core_curves)
