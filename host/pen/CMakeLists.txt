# The pen path, the same for every source: devices and their raw reports (PenSource), quirks,
# normalization onto the canvas, pressure curves, proximity, strokes, gestures, the pipeline that
# chains them, several sources at once, and whether a node may be opened.
inkshape_host_folder(pen
  SOURCES src/quirks.cpp src/quirk_values.cpp src/canvas_mapping.cpp src/pressure_curve.cpp src/normalizer.cpp
          src/proximity_tracker.cpp src/stroke_builder.cpp src/pen_gestures.cpp src/pen_pipeline.cpp
          src/multi_pen_source.cpp src/device_access.cpp src/tablet_nodes.cpp
  PUBLIC inkshape::host_hid inkshape::core_sketch inkshape::util)
target_compile_definitions(inkshape_host_pen PRIVATE
  INKSHAPE_QUIRKS_SOURCE_DIR="${INKSHAPE_SOURCE_DATA_DIR}/quirks"
  INKSHAPE_UDEV_RULES_SOURCE="${INKSHAPE_UDEV_RULES}"
  INKSHAPE_UDEV_RULES_INSTALLED="${CMAKE_INSTALL_PREFIX}/lib/udev/rules.d/70-inkshape-tablets.rules")
