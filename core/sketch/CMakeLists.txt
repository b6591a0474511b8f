# Strokes, sketches, views, modes and the core's exceptions: what every system reads.
inkshape_core_folder(sketch SOURCES src/sketch.cpp src/errors.cpp src/camera.cpp src/counted.cpp PUBLIC Eigen3::Eigen)
