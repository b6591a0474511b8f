# Constructive blobs (seed chapter 4): inflation, merges and over-sketching of implicit blobs.
inkshape_core_folder(blobs
  SOURCES src/inflation.cpp src/blob.cpp src/merge.cpp src/guided_merge.cpp src/stroke_projection.cpp src/oversketch.cpp
          src/mesh_conversion.cpp
  PUBLIC inkshape::core_implicit)
