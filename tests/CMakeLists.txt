find_package(GTest REQUIRED)
include(GoogleTest)

set(INKSHAPE_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")

function(inkshape_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock inkshape_warnings)
  target_compile_definitions(${name} PRIVATE INKSHAPE_TEST_DATA="${INKSHAPE_TEST_DATA}"
    INKSHAPE_QUIRKS_DIR="${INKSHAPE_SOURCE_DATA_DIR}/quirks")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()
