find_package(GTest REQUIRED)
include(GoogleTest)

set(INKSHAPE_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")

function(inkshape_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock inkshape_warnings)
  # Tests build layouts with designated aggregates whose trailing members keep their defaults.
  target_compile_options(${name} PRIVATE -Wno-missing-field-initializers)
  target_compile_definitions(${name} PRIVATE INKSHAPE_TEST_DATA="${INKSHAPE_TEST_DATA}"
    INKSHAPE_QUIRKS_DIR="${INKSHAPE_SOURCE_DATA_DIR}/quirks")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

inkshape_test(core_tests
  core/sketch_json_test.cpp
  core/mesh_test.cpp
  core/variational_implicit_test.cpp
  core/polygonizer_test.cpp
  core/blob_test.cpp
  core/hierarchy_test.cpp
  core/symmetrize_test.cpp
  core/merge_test.cpp
  core/guided_merge_test.cpp
  core/oversketch_test.cpp
  core/session_test.cpp
  core/session_json_test.cpp)
target_link_libraries(core_tests PRIVATE inkshape::core inkshape::replay)

inkshape_test(device_proto_tests device_proto/firmware_test.cpp)
target_link_libraries(device_proto_tests PRIVATE inkshape::device_proto inkshape::host)
add_test(NAME device_proto.freestanding
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:inkshape_device_proto>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/device_proto/freestanding_check.cmake)

inkshape_test(host_tests
  host/report_descriptor_test.cpp
  host/pen_layout_test.cpp
  host/report_decoder_test.cpp
  host/normalizer_test.cpp
  host/stroke_builder_test.cpp
  host/quirks_test.cpp
  host/uclogic_params_test.cpp
  host/hid_pen_source_test.cpp)
target_link_libraries(host_tests PRIVATE inkshape::host inkshape::host_hid inkshape::replay inkshape::device_proto)

inkshape_test(replay_tests
  replay/hid_recording_test.cpp
  replay/usbhid_dump_test.cpp
  replay/synth_test.cpp
  replay/trace_decode_test.cpp
  replay/trace_pen_source_test.cpp)
target_link_libraries(replay_tests PRIVATE inkshape::replay inkshape::host inkshape::device_proto)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(device_proto_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(host_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(replay_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

if(INKSHAPE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(host_bench bench/host_bench.cpp)
  target_link_libraries(host_bench PRIVATE benchmark::benchmark inkshape::replay inkshape::host inkshape_warnings)
  set_target_properties(host_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
endif()
