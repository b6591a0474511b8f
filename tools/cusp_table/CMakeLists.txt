add_library(inkshape_cusp_table src/walk_field.cpp src/meeting_search.cpp)
add_library(inkshape::cusp_table ALIAS inkshape_cusp_table)
target_include_directories(inkshape_cusp_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(inkshape_cusp_table PUBLIC inkshape::core_completion PRIVATE inkshape_warnings)
target_compile_options(inkshape_cusp_table PRIVATE -O3)

add_executable(inkshape-cusp-table src/main.cpp)
target_link_libraries(inkshape-cusp-table PRIVATE inkshape::cusp_table inkshape::util nlohmann_json::nlohmann_json CLI11::CLI11 inkshape_warnings)
