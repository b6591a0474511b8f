# A kiosk embedding the core without the daemon: built against an installed inkshape.
#   cmake -S examples/embed_session -B build-example -DCMAKE_PREFIX_PATH=/where/inkshape/is/installed
cmake_minimum_required(VERSION 3.25)
project(embed_session LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(inkshape 0.1 REQUIRED)
add_executable(embed_session main.cpp)
target_link_libraries(embed_session PRIVATE inkshape::core)
