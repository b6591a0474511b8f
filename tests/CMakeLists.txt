find_package(GTest REQUIRED)
include(GoogleTest)

set(INKSHAPE_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")

# The headers most test files parse, precompiled once (in core_tests) and reused by every test
# executable: parsing them was most of a test file's compile (docs/build_time.md).
set(INKSHAPE_TEST_PCH <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <algorithm> <array> <chrono> <cmath>
  <filesystem> <fstream> <functional> <map> <memory> <optional> <set> <sstream> <string> <thread> <vector>)

function(inkshape_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock inkshape_warnings)
  # Tests build layouts with designated aggregates whose trailing members keep their defaults.
  target_compile_options(${name} PRIVATE -Wno-missing-field-initializers)
  # GCC 12 reports false out-of-bounds copies inside libstdc++'s std::string once its headers come
  # from the precompiled header (the same files compile silently without it).
  target_compile_options(${name} PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
  if(name STREQUAL "core_tests")
    target_precompile_headers(${name} PRIVATE ${INKSHAPE_TEST_PCH})
  else()
    target_precompile_headers(${name} REUSE_FROM core_tests)
  endif()
  target_compile_definitions(${name} PRIVATE INKSHAPE_TEST_DATA="${INKSHAPE_TEST_DATA}"
    INKSHAPE_QUIRKS_DIR="${INKSHAPE_SOURCE_DATA_DIR}/quirks")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

# The test oracles (known surfaces, their true visible contours, the fidelity sweep's scenes,
# hand-drawn variants), compiled once for every test and benchmark that uses them: as header-only
# code each of the 25 files including them compiled them again (docs/build_time.md).
add_library(inkshape_test_oracles STATIC core/visible_contours.cpp core/oracle_surfaces.cpp core/hand_drawn.cpp)
target_include_directories(inkshape_test_oracles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_link_libraries(inkshape_test_oracles PUBLIC inkshape::core PRIVATE inkshape_warnings)

inkshape_test(core_tests
  core/sketch/errors_test.cpp
  core/sketch/camera_test.cpp
  core/sketch/counted_test.cpp
  core/sketch/sketch_test.cpp
  core/geometry/bezier_test.cpp
  core/geometry/contour_generator_test.cpp
  core/geometry/mesh_test.cpp
  core/geometry/silhouette_test.cpp
  core/geometry/mesh_topology_test.cpp
  core/geometry/polyline_test.cpp
  core/implicit/centre_selection_test.cpp
  core/implicit/growing_fit_test.cpp
  core/implicit/polygonizer_test.cpp
  core/implicit/implicit_remeshing_test.cpp
  core/implicit/variational_implicit_test.cpp
  core/blobs/blob_test.cpp
  core/blobs/guided_merge_test.cpp
  core/blobs/inflation_test.cpp
  core/blobs/merge_test.cpp
  core/blobs/oversketch_test.cpp
  core/blobs/mesh_conversion_test.cpp
  core/completion/clean_stroke_test.cpp
  core/completion/completability_test.cpp
  core/completion/completion_energy_test.cpp
  core/completion/contour_junctions_test.cpp
  core/completion/figural_completion_test.cpp
  core/completion/hidden_contour_test.cpp
  core/completion/hidden_cusp_table_test.cpp
  core/completion/huffman_validator_test.cpp
  core/completion/labeled_drawing_test.cpp
  core/completion/pairing_search_test.cpp
  core/completion/stroke_cleanup_test.cpp
  core/completion/stroke_joins_test.cpp
  core/completion/stroke_smoothing_test.cpp
  core/completion/tee_snapping_test.cpp
  core/contour/contour_surface_test.cpp
  core/contour/component_tilt_test.cpp
  core/contour/control_points_test.cpp
  core/contour/embedding_test.cpp
  core/contour/energy_inflation_test.cpp
  core/contour/layer_offset_test.cpp
  core/contour/mass_spring_inflation_test.cpp
  core/contour/paneling_test.cpp
  core/contour/panels_test.cpp
  core/contour/planar_triangulation_test.cpp
  core/contour/round_sections_test.cpp
  core/contour/self_intersections_test.cpp
  core/contour/sheet_crossings_test.cpp
  core/contour/stack_order_test.cpp
  core/contour/surface_remeshing_test.cpp
  core/scene/blob_operations_test.cpp
  core/scene/blob_parts_test.cpp
  core/scene/contour_operations_test.cpp
  core/scene/contour_parts_test.cpp
  core/scene/control_point_drag_test.cpp
  core/scene/curve_operations_test.cpp
  core/scene/curve_parts_test.cpp
  core/scene/hierarchy_test.cpp
  core/scene/silhouette_cache_test.cpp
  core/scene/part_motion_test.cpp
  core/scene/picking_test.cpp
  core/scene/scene_operations_test.cpp
  core/scene/scene_test.cpp
  core/scene/session_state_test.cpp
  core/scene/session_test.cpp
  core/scene/symmetrize_test.cpp
  core/curves/bishop_frames_test.cpp
  core/curves/epipolar_lines_test.cpp
  core/curves/redraw_test.cpp
  core/curves/redraw_alignment_test.cpp
  core/curves/redraw_confidence_test.cpp
  core/curves/sight_line_depths_test.cpp
  core/curves/cross_section_test.cpp
  core/curves/generalized_cylinder_test.cpp
  core/curves/curve_edits_test.cpp
  core/io/scene_export_test.cpp
  core/io/session_json_test.cpp
  core/io/sketch_json_test.cpp)
# The growing fit is private to core/implicit (core/implicit/src/growing_fit.h); its test alone sees it.
set_source_files_properties(core/implicit/growing_fit_test.cpp PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/core/implicit/src)
# tinygltf reads the exported .glb back: an independent reader of what we write.
target_link_libraries(core_tests PRIVATE inkshape::core inkshape::replay inkshape_test_oracles TinyGLTF::TinyGLTF)

# The core's dependency rule (core/CMakeLists.txt): an include across it does not compile.
function(inkshape_layering_case name folder expect header)
  add_library(layering_${name} OBJECT EXCLUDE_FROM_ALL core/layering/${name}.cpp)
  target_link_libraries(layering_${name} PRIVATE inkshape::core_${folder})
  add_test(NAME core.layering.${name}
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DTARGET=layering_${name} -DEXPECT=${expect}
            -DHEADER=${header} -P ${CMAKE_CURRENT_SOURCE_DIR}/core/layering/layering.cmake)
  # One build at a time in the build tree.
  set_tests_properties(core.layering.${name} PROPERTIES RESOURCE_LOCK build_tree)
endfunction()
inkshape_layering_case(completion_includes_blobs completion fail inkshape/core/blobs/blob.h)
inkshape_layering_case(blobs_includes_completion blobs fail inkshape/core/completion/figural_completion.h)
inkshape_layering_case(geometry_includes_implicit geometry fail inkshape/core/implicit/variational_implicit.h)
inkshape_layering_case(scene_includes_io scene fail inkshape/core/io/scene_export.h)
inkshape_layering_case(contour_includes_blobs contour fail inkshape/core/blobs/blob.h)
inkshape_layering_case(completion_includes_contour completion fail inkshape/core/contour/contour_surface.h)
inkshape_layering_case(completion_includes_geometry completion pass none)
inkshape_layering_case(curves_includes_implicit curves fail inkshape/core/implicit/variational_implicit.h)
inkshape_layering_case(curves_includes_contour curves fail inkshape/core/contour/contour_surface.h)

# The host's dependency rule (host/CMakeLists.txt): an include across it does not compile.
function(inkshape_host_layering_case name target expect header)
  add_library(layering_host_${name} OBJECT EXCLUDE_FROM_ALL host/layering/${name}.cpp)
  target_link_libraries(layering_host_${name} PRIVATE ${target})
  add_test(NAME host.layering.${name}
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DTARGET=layering_host_${name} -DEXPECT=${expect}
            -DHEADER=${header} -P ${CMAKE_CURRENT_SOURCE_DIR}/core/layering/layering.cmake)
  set_tests_properties(host.layering.${name} PROPERTIES RESOURCE_LOCK build_tree)
endfunction()
inkshape_host_layering_case(hid_includes_pen inkshape::host_hid fail inkshape/host/pen/normalizer.h)
inkshape_host_layering_case(pen_includes_evdev inkshape::host_pen fail inkshape/host/evdev/evdev_pen_source.h)
inkshape_host_layering_case(pen_includes_recordings inkshape::host_pen fail inkshape/host/recordings/recording.h)
inkshape_host_layering_case(pen_includes_daemon inkshape::host_pen fail inkshape/host/daemon/daemon.h)
inkshape_host_layering_case(pen_includes_hidapi_h inkshape::host_pen fail hidapi.h)
inkshape_host_layering_case(evdev_includes_serial inkshape::host_evdev fail inkshape/host/serial/serial_port.h)
inkshape_host_layering_case(evdev_includes_hidapi inkshape::host_evdev fail inkshape/host/hidapi/hid_pen_source.h)
inkshape_host_layering_case(evdev_includes_recordings inkshape::host_evdev fail inkshape/host/recordings/evdev_recording.h)
inkshape_host_layering_case(serial_includes_evdev inkshape::host_serial fail inkshape/host/evdev/evdev_device.h)
inkshape_host_layering_case(hidapi_includes_evdev inkshape::host_hidapi fail inkshape/host/evdev/evdev_node.h)
inkshape_host_layering_case(hidapi_includes_serial inkshape::host_hidapi fail inkshape/host/serial/serial_pen_source.h)
inkshape_host_layering_case(recordings_includes_hidapi inkshape::host_recordings fail inkshape/host/hidapi/hid_pen_source.h)
inkshape_host_layering_case(recordings_includes_serial inkshape::host_recordings fail inkshape/host/serial/serial_port.h)
inkshape_host_layering_case(recordings_includes_evdev inkshape::host_recordings pass none)
inkshape_host_layering_case(daemon_includes_pen inkshape::daemon pass none)
inkshape_host_layering_case(tablets_includes_recordings inkshape::host_tablets fail inkshape/host/recordings/recording.h)
inkshape_host_layering_case(tablets_includes_daemon inkshape::host_tablets fail inkshape/host/daemon/daemon.h)

inkshape_test(device_proto_tests
  device_proto/firmware_test.cpp
  device_proto/pen_script_test.cpp
  device_proto/serial_frame_test.cpp
  device_proto/serial_requests_test.cpp
  device_proto/tablet_app_test.cpp)
target_link_libraries(device_proto_tests PRIVATE inkshape::device_proto inkshape::host)
# The firmware image (device-proto/board) booted under qemu-system-arm; without the toolchain or
# qemu its tests skip, saying which is missing (scripts/bootstrap installs both).
inkshape_test(firmware_tests device_proto/mps2_an386_firmware_test.cpp)
target_link_libraries(firmware_tests PRIVATE inkshape::device_proto inkshape::host inkshape::daemon inkshape::util)
target_include_directories(firmware_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(firmware_tests PRIVATE INKSHAPE_FIRMWARE_ELF="${INKSHAPE_FIRMWARE_ELF}"
  INKSHAPE_REPLAY="$<TARGET_FILE:inkshape-replay>")
add_dependencies(firmware_tests inkshape-replay)
if(TARGET inkshape_firmware)
  # The image's budget is enforced: the size check passes on it and fails on a smaller budget.
  set(FIRMWARE_SIZE_CHECK -DSIZE=arm-none-eabi-size -DELF=${INKSHAPE_FIRMWARE_ELF}
      -P ${PROJECT_SOURCE_DIR}/device-proto/board/firmware_size.cmake)
  # Both ways on the exit code (a pass regex would hide it): within the budget the check succeeds,
  # under a smaller flash or RAM budget the same check fails, saying why.
  add_test(NAME firmware.size_within_budget
    COMMAND ${CMAKE_COMMAND} -DFLASH_LIMIT=16384 -DRAM_LIMIT=4096 ${FIRMWARE_SIZE_CHECK})
  set_tests_properties(firmware.size_within_budget PROPERTIES FAIL_REGULAR_EXPRESSION "over its budget")
  add_test(NAME firmware.size_over_flash_budget_fails
    COMMAND ${CMAKE_COMMAND} -DFLASH_LIMIT=2048 -DRAM_LIMIT=4096 ${FIRMWARE_SIZE_CHECK})
  add_test(NAME firmware.size_over_ram_budget_fails
    COMMAND ${CMAKE_COMMAND} -DFLASH_LIMIT=16384 -DRAM_LIMIT=256 ${FIRMWARE_SIZE_CHECK})
  set_tests_properties(firmware.size_over_flash_budget_fails firmware.size_over_ram_budget_fails PROPERTIES WILL_FAIL TRUE)
  # The semihosting power-off is in the emulator's image only.
  add_test(NAME firmware.power_off_only_in_the_emulator_image
    COMMAND ${CMAKE_COMMAND} -DOBJDUMP=arm-none-eabi-objdump -DEMULATED=${INKSHAPE_FIRMWARE_ELF}
            -DBOARD=${INKSHAPE_FIRMWARE_BOARD_ELF} -P ${CMAKE_CURRENT_SOURCE_DIR}/device_proto/power_off_check.cmake)
endif()
if(TARGET inkshape_firmware)
  add_dependencies(firmware_tests inkshape_firmware)
endif()
add_test(NAME device_proto.freestanding
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:inkshape_device_proto>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/device_proto/freestanding_check.cmake)

inkshape_test(host_tests
  host/hid/report_descriptor_test.cpp
  host/hid/pen_layout_test.cpp
  host/hid/report_decoder_test.cpp
  host/pen/normalizer_test.cpp
  host/pen/pressure_curve_test.cpp
  host/pen/canvas_mapping_test.cpp
  host/pen/pen_pipeline_test.cpp
  host/pen/stroke_builder_test.cpp
  host/pen/quirks_test.cpp
  host/pen/quirk_values_test.cpp
  host/pen/proximity_tracker_test.cpp
  host/pen/device_access_test.cpp
  host/daemon/scene_writer_test.cpp
  host/daemon/daemon_test.cpp
  host/daemon/daemon_curves_test.cpp
  host/daemon/mode_tool_test.cpp
  host/daemon/blob_tool_test.cpp
  host/daemon/contour_tool_test.cpp
  host/daemon/curve_tool_test.cpp
  host/daemon/kiosk_reset_test.cpp
  host/daemon/kiosk_config_test.cpp
  host/daemon/pen_input_test.cpp
  host/daemon/daemon_setup_test.cpp
  host/daemon/scene_frames_test.cpp
  host/daemon/contour_overlay_test.cpp
  host/daemon/curve_overlay_test.cpp
  host/daemon/curve_pen_test.cpp
  host/serial/serial_port_test.cpp
  host/serial/serial_pen_source_test.cpp
  host/serial/tty_identity_test.cpp
  host/hid/uclogic_params_test.cpp
  host/hidapi/uclogic_init_test.cpp
  host/hidapi/hid_pen_source_test.cpp
  host/hidapi/usb_control_test.cpp
  host/daemon/mesh_server_test.cpp
  host/pen/pen_gestures_test.cpp
  host/pen/multi_pen_source_test.cpp
  host/recordings/hid_recording_test.cpp
  host/recordings/usbhid_dump_test.cpp
  host/evdev/evdev_device_test.cpp
  host/evdev/evdev_pen_state_test.cpp
  host/evdev/evdev_reports_test.cpp
  host/recordings/evdev_recording_test.cpp
  host/recordings/libinput_record_test.cpp
  host/recordings/trace_format_test.cpp
  host/evdev/evdev_nodes_test.cpp
  host/evdev/evdev_node_test.cpp
  host/evdev/evdev_pen_source_test.cpp
  host/pen/tablet_nodes_test.cpp
  host/recordings/trace_pen_source_test.cpp
  host/tablets/open_tablet_test.cpp)
target_link_libraries(host_tests PRIVATE inkshape_test_oracles inkshape::host inkshape::host_hidapi inkshape::host_tablets inkshape::daemon inkshape::replay inkshape::core inkshape::device_proto)

inkshape_test(util_tests util/text_file_test.cpp util/config_lines_test.cpp util/allocator_policy_test.cpp)
target_link_libraries(util_tests PRIVATE inkshape::util)
inkshape_test(viewer_tests viewer/camera_test.cpp viewer/overlay_handles_test.cpp)
target_link_libraries(viewer_tests PRIVATE inkshape::viewer)
inkshape_test(protocol_tests protocol/protocol_test.cpp)
target_link_libraries(protocol_tests PRIVATE inkshape::protocol)

inkshape_test(replay_tests
  replay/synth_test.cpp
  replay/trace_decode_test.cpp)
target_link_libraries(replay_tests PRIVATE inkshape::replay inkshape::host inkshape::core_io inkshape::device_proto)
inkshape_test(cusp_table_tests
  cusp_table/walk_field_test.cpp
  cusp_table/meeting_search_test.cpp)
target_link_libraries(cusp_table_tests PRIVATE inkshape::cusp_table)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_include_directories(device_proto_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# quirk_values_test.cpp tests a private header of host/pen/src.
target_include_directories(host_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/host/pen/src)
# The daemon's exported sessions are replayed by the inkshape command, as a user would.
target_compile_definitions(host_tests PRIVATE INKSHAPE_CLI="$<TARGET_FILE:inkshape>")
add_dependencies(host_tests inkshape)
target_include_directories(replay_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(util_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(protocol_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

if(INKSHAPE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # Every Google Benchmark runs under the programs' allocator policy (bench/bench_main.cpp).
  add_library(inkshape_bench_main OBJECT bench/bench_main.cpp)
  target_link_libraries(inkshape_bench_main PUBLIC benchmark::benchmark inkshape::util PRIVATE inkshape_warnings)
  add_executable(host_bench bench/host_bench.cpp)
  target_link_libraries(host_bench PRIVATE inkshape_bench_main inkshape::host inkshape::replay inkshape_warnings)
  set_target_properties(host_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
  add_executable(curves_bench bench/curves_bench.cpp)
  target_link_libraries(curves_bench PRIVATE inkshape_bench_main inkshape::core inkshape_warnings)
  set_target_properties(curves_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
  add_executable(core_bench bench/core_bench.cpp)
  target_link_libraries(core_bench PRIVATE inkshape_bench_main inkshape_test_oracles inkshape::core inkshape::protocol inkshape_warnings)
  target_compile_definitions(core_bench PRIVATE INKSHAPE_SKETCHES="${INKSHAPE_TEST_DATA}/sketches")
  set_target_properties(core_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
  add_executable(contour_fidelity bench/contour_fidelity.cpp)
  target_link_libraries(contour_fidelity PRIVATE inkshape_test_oracles inkshape::core inkshape::util inkshape_warnings)
  target_include_directories(contour_fidelity PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
  set_target_properties(contour_fidelity PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
  add_executable(daemon_bench bench/daemon_bench.cpp bench/daemon_edit_bench.cpp)
  target_link_libraries(daemon_bench PRIVATE inkshape_bench_main inkshape::daemon inkshape::replay inkshape::core_io inkshape_warnings)
  target_compile_definitions(daemon_bench PRIVATE INKSHAPE_SKETCHES="${INKSHAPE_TEST_DATA}/sketches"
    INKSHAPE_FIRMWARE_ELF="${INKSHAPE_FIRMWARE_ELF}")
  target_include_directories(daemon_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(daemon_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
  add_executable(firmware_bench bench/firmware_bench.cpp)
  target_link_libraries(firmware_bench PRIVATE inkshape_bench_main inkshape::host inkshape_warnings)
  target_include_directories(firmware_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(firmware_bench PRIVATE INKSHAPE_FIRMWARE_ELF="${INKSHAPE_FIRMWARE_ELF}")
  set_target_properties(firmware_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
  if(TARGET inkshape_firmware)
    add_dependencies(firmware_bench inkshape_firmware)
  endif()
  # Not a Google Benchmark, and not built by default (CGAL's remesher is a heavy header): the
  # display-mesh options side by side (docs/implicit_surfaces.md §4).
  find_package(CGAL REQUIRED)
  add_executable(mesh_options_compare EXCLUDE_FROM_ALL bench/mesh_options_compare.cpp)
  target_link_libraries(mesh_options_compare PRIVATE inkshape::core CGAL::CGAL inkshape_warnings)
  target_include_directories(mesh_options_compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
  target_compile_definitions(mesh_options_compare PRIVATE INKSHAPE_SKETCHES="${INKSHAPE_TEST_DATA}/sketches")
  set_target_properties(mesh_options_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
  # Not a Google Benchmark: an hour of kiosk visitors through the daemon, memory and export folder.
  add_executable(kiosk_soak bench/kiosk_soak.cpp)
  target_link_libraries(kiosk_soak PRIVATE inkshape::daemon inkshape::replay inkshape::util inkshape_warnings)
  target_include_directories(kiosk_soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(kiosk_soak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
endif()

# The inkshape command on files, as a user runs it.
set(SKETCHES ${INKSHAPE_TEST_DATA}/sketches)
set(CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${CLI_OUT})
add_test(NAME cli.inflate_animal
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:inkshape>;inflate;${SKETCHES}/animal_blobs.json;--mode;blobs;-o;${CLI_OUT}/animal.glb;-o;${CLI_OUT}/animal.obj;--report;${CLI_OUT}/animal.json"
          -DREPORT=${CLI_OUT}/animal.json -DPARTS=7 -DROOTS=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_report.cmake)
# seed ch. 5 through `inkshape run`: a body, a tail drawn, redrawn from the side, sectioned, made a
# cylinder and merged into the body: one closed part.
add_test(NAME cli.run_curves_session
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:inkshape>;run;${INKSHAPE_TEST_DATA}/sessions/lizard_tail.json;-o;${CLI_OUT}/lizard.glb;--report;${CLI_OUT}/lizard.json"
          -DREPORT=${CLI_OUT}/lizard.json -DPARTS=1 -DROOTS=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_report.cmake)
add_test(NAME cli.run_session
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:inkshape>;run;${INKSHAPE_TEST_DATA}/sessions/animal_session.json;-o;${CLI_OUT}/session.glb;--report;${CLI_OUT}/session.json"
          -DREPORT=${CLI_OUT}/session.json -DPARTS=10 -DROOTS=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_report.cmake)
add_test(NAME cli.inflate_pressure_depth
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:inkshape>;inflate;${SKETCHES}/animal_blobs.json;--mode;blobs;--pressure-depth;-o;${CLI_OUT}/animal_pressure.obj;--report;${CLI_OUT}/animal_pressure.json"
          -DREPORT=${CLI_OUT}/animal_pressure.json -DPARTS=7 -DROOTS=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_report.cmake)
add_test(NAME cli.inflate_open_stroke_is_refused
  COMMAND inkshape inflate ${SKETCHES}/open_segment.json --mode blobs -o ${CLI_OUT}/open.glb)
set_tests_properties(cli.inflate_open_stroke_is_refused PROPERTIES PASS_REGULAR_EXPRESSION "strokes\\[0\\] \\(stroke\\): stroke is open")
# Contour mode (seed ch. 3): the bean's sketch is a contour drawing, so it is the default mode.
add_test(NAME cli.inflate_contour_bean
  COMMAND inkshape inflate ${SKETCHES}/bean.json -o ${CLI_OUT}/bean_contour.glb -o ${CLI_OUT}/bean_contour.obj
          --report ${CLI_OUT}/bean_contour.json)
set_tests_properties(cli.inflate_contour_bean PROPERTIES PASS_REGULAR_EXPRESSION "1 tee, 1 cusp; alternative 1 of 1"
  FIXTURES_SETUP bean_contour)
add_test(NAME cli.inflate_contour_report
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_contour_report.py ${CLI_OUT}/bean_contour.json 0)
set_tests_properties(cli.inflate_contour_report PROPERTIES FIXTURES_REQUIRED bean_contour)
add_test(NAME cli.inflate_contour_torus_mass_spring
  COMMAND inkshape inflate ${SKETCHES}/torus.json --mode contour --inflation mass-spring --remesh -o ${CLI_OUT}/torus.stl
          --report ${CLI_OUT}/torus_contour.json)
set_tests_properties(cli.inflate_contour_torus_mass_spring PROPERTIES FIXTURES_SETUP torus_contour)
add_test(NAME cli.inflate_contour_torus_report
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_contour_report.py ${CLI_OUT}/torus_contour.json 1)
set_tests_properties(cli.inflate_contour_torus_report PROPERTIES FIXTURES_REQUIRED torus_contour)
# A ring drawn as two nested ellipses lies in its most compact plane; --flat-rings keeps it flat.
add_test(NAME cli.inflate_contour_torus_tilted
  COMMAND inkshape inflate ${SKETCHES}/torus.json -o ${CLI_OUT}/torus_tilted.obj)
add_test(NAME cli.inflate_contour_torus_flat
  COMMAND inkshape inflate ${SKETCHES}/torus.json --flat-rings -o ${CLI_OUT}/torus_flat.obj)
set_tests_properties(cli.inflate_contour_torus_tilted cli.inflate_contour_torus_flat PROPERTIES FIXTURES_SETUP torus_rings)
add_test(NAME cli.inflate_contour_ring_tilt
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_ring_tilt.py ${CLI_OUT}/torus_tilted.obj ${CLI_OUT}/torus_flat.obj)
set_tests_properties(cli.inflate_contour_ring_tilt PROPERTIES FIXTURES_REQUIRED torus_rings)
add_test(NAME cli.inflate_contour_impossible_names_reason
  COMMAND inkshape inflate ${SKETCHES}/open_segment.json --mode contour -o ${CLI_OUT}/open.glb)
set_tests_properties(cli.inflate_contour_impossible_names_reason PROPERTIES PASS_REGULAR_EXPRESSION "open segment")
add_test(NAME cli.inflate_contour_impossible_exits_1
  COMMAND inkshape inflate ${SKETCHES}/open_segment.json --mode contour -o ${CLI_OUT}/open.glb)
set_tests_properties(cli.inflate_contour_impossible_exits_1 PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.inflate_contour_missing_alternative
  COMMAND inkshape inflate ${SKETCHES}/bean.json --alternative 3 -o ${CLI_OUT}/bean3.glb)
set_tests_properties(cli.inflate_contour_missing_alternative PROPERTIES PASS_REGULAR_EXPRESSION "alternative 3 of 1 does not exist")
add_test(NAME cli.inflate_blobs_refuses_contour_options
  COMMAND inkshape inflate ${SKETCHES}/circle.json --mode blobs --inflation energy -o ${CLI_OUT}/c.glb)
set_tests_properties(cli.inflate_blobs_refuses_contour_options PROPERTIES PASS_REGULAR_EXPRESSION "contour only")
add_test(NAME cli.unknown_format_is_refused
  COMMAND inkshape inflate ${SKETCHES}/circle.json --mode blobs -o ${CLI_OUT}/circle.fbx)
set_tests_properties(cli.unknown_format_is_refused PROPERTIES PASS_REGULAR_EXPRESSION "unknown mesh format")
add_test(NAME cli.complete_bean COMMAND inkshape complete ${SKETCHES}/bean.json --json --svg ${CLI_OUT}/bean.svg)
add_test(NAME cli.complete_open_segment_is_refused COMMAND inkshape complete ${SKETCHES}/open_segment.json)
set_tests_properties(cli.complete_open_segment_is_refused PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.complete_clockwise_names_reason COMMAND inkshape complete ${SKETCHES}/clockwise_outline.json --json)
set_tests_properties(cli.complete_clockwise_names_reason PROPERTIES PASS_REGULAR_EXPRESSION "\"reason\": \"clockwise_outline\"")
add_test(NAME cli.cusp_table_small_run COMMAND inkshape-cusp-table -o ${CLI_OUT}/tiny_table.inc --grid -20 40 30 16
  --alpha-bins 4 --phi-bins 4 --scales 4,8 --min-walks 2000 --max-walks 8000 --probe 2 --threads 1 --min-distance 0.3 --branch-margin 0.02 --side-steps 8)
set_tests_properties(cli.cusp_table_small_run PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*tiny_table.inc: 32 cells")
add_test(NAME cli.replay_synth_away
  COMMAND inkshape-replay synth ${SKETCHES}/two_blobs.json --away 3 -o ${CLI_OUT}/two_blobs_away.hid.txt)
set_tests_properties(cli.replay_synth_away PROPERTIES PASS_REGULAR_EXPRESSION "2 strokes -> 793 reports, 7.0[0-9] s")
add_test(NAME cli.replay_record_a_missing_tablet_names_the_fix
  COMMAND inkshape-replay record --device /dev/hidraw250 -o ${CLI_OUT}/missing.hid.txt)
set_tests_properties(cli.replay_record_a_missing_tablet_names_the_fix PROPERTIES
  PASS_REGULAR_EXPRESSION "/dev/hidraw250: it does not exist.*fix: plug the tablet in")
add_test(NAME cli.replay_devices_json COMMAND inkshape-replay devices --json)
set_tests_properties(cli.replay_devices_json PROPERTIES PASS_REGULAR_EXPRESSION "^\\[")
add_test(NAME cli.help COMMAND inkshape run --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "session/1")

# End to end under Xvfb with Mesa's llvmpipe: trace -> inkshaped -> inkshape-view screenshot.
add_executable(screenshot_iou e2e/screenshot_iou.cpp)
target_link_libraries(screenshot_iou PRIVATE inkshape::core PNG::PNG)
add_executable(hand_drawn_sketch e2e/hand_drawn_sketch.cpp)
target_link_libraries(hand_drawn_sketch PRIVATE inkshape_test_oracles inkshape::core inkshape::util inkshape_warnings)
add_executable(oracle_fidelity e2e/oracle_fidelity.cpp)
target_link_libraries(oracle_fidelity PRIVATE inkshape_test_oracles inkshape::core inkshape::util inkshape_warnings)
add_executable(screenshot_colours e2e/screenshot_colours.cpp)
target_link_libraries(screenshot_colours PRIVATE PNG::PNG)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME e2e.live_blobs
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/live_blobs.sh ${PROJECT_BINARY_DIR} ${SKETCHES}/animal_blobs.json
            ${CMAKE_CURRENT_BINARY_DIR}/e2e_live_blobs $<TARGET_FILE:screenshot_iou>)
  set_tests_properties(e2e.live_blobs PROPERTIES TIMEOUT 180)
  add_test(NAME e2e.live_contour
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/live_contour.sh ${PROJECT_BINARY_DIR} ${SKETCHES}/bean.json
            ${CMAKE_CURRENT_BINARY_DIR}/e2e_live_contour $<TARGET_FILE:screenshot_iou>)
  set_tests_properties(e2e.live_contour PROPERTIES TIMEOUT 180)
  # The same, drawn by hand (tests/core/hand_drawn.h, a seed that draws the bean in pieces): the
  # daemon joins the pieces and says so, and the surface is the exact drawing's.
  add_test(NAME e2e.live_contour_hand_drawn
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/live_contour.sh ${PROJECT_BINARY_DIR} ${SKETCHES}/bean.json
            ${CMAKE_CURRENT_BINARY_DIR}/e2e_live_contour_hand $<TARGET_FILE:screenshot_iou> $<TARGET_FILE:hand_drawn_sketch> 4)
  set_tests_properties(e2e.live_contour_hand_drawn PROPERTIES TIMEOUT 180)
  # A bean whose true surface is known (tests/core/oracle_surfaces.h), through the daemon: its
  # surface must come within the fidelity bench's figures of the truth (the bean 6.6 %, 57 degrees,
  # 0.40 % of edges over 20; the tilted torus, a ring in its plane, 2.2 %, 80 degrees, 0.62 %).
  add_test(NAME e2e.live_contour_oracle_bean
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/live_contour_oracle.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/e2e_live_contour_oracle $<TARGET_FILE:screenshot_iou>
            $<TARGET_FILE:oracle_fidelity> "bean 60/-60" 0.075 75 0.007)
  add_test(NAME e2e.live_contour_oracle_tilted_torus
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/live_contour_oracle.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/e2e_live_contour_oracle_torus $<TARGET_FILE:screenshot_iou>
            $<TARGET_FILE:oracle_fidelity> "torus tilted 66" 0.035 85 0.01 "2 tees, 2 cusps" 1)
  set_tests_properties(e2e.live_contour_oracle_bean e2e.live_contour_oracle_tilted_torus PROPERTIES TIMEOUT 180)
  add_test(NAME e2e.live_curves
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/live_curves.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/e2e_live_curves $<TARGET_FILE:screenshot_colours>)
  set_tests_properties(e2e.live_curves PROPERTIES TIMEOUT 180)
  add_test(NAME e2e.kiosk_fullscreen
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/fullscreen.sh ${PROJECT_BINARY_DIR} ${SKETCHES}/two_blobs.json
            ${CMAKE_CURRENT_BINARY_DIR}/e2e_fullscreen)
  set_tests_properties(e2e.kiosk_fullscreen PROPERTIES TIMEOUT 180)
endif()
add_test(NAME e2e.device_lost_mid_stroke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/device_lost.sh ${PROJECT_BINARY_DIR} ${SKETCHES}/two_blobs.json
          ${CMAKE_CURRENT_BINARY_DIR}/e2e_device_lost)
set_tests_properties(e2e.device_lost_mid_stroke PROPERTIES TIMEOUT 120)
add_test(NAME e2e.demo_traces
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/demo_traces.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/e2e_demo_traces $<TARGET_FILE:oracle_fidelity> 0.08 110)
set_tests_properties(e2e.demo_traces PROPERTIES TIMEOUT 120)
add_test(NAME e2e.embedding
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/embedding.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e_embedding)
set_tests_properties(e2e.embedding PROPERTIES TIMEOUT 300)
file(WRITE ${CLI_OUT}/bad.conf "canvas = 800x600\nactive-area = 10, 10, 5, 5\n")
add_test(NAME cli.daemon_bad_config_names_the_line
  COMMAND inkshaped --config ${CLI_OUT}/bad.conf --replay ${PROJECT_SOURCE_DIR}/data/traces/animal_blobs.hid.txt)
set_tests_properties(cli.daemon_bad_config_names_the_line PROPERTIES PASS_REGULAR_EXPRESSION "bad.conf:2: active-area")
file(WRITE ${CLI_OUT}/bad_grab.conf "grab = maybe\n")
add_test(NAME cli.daemon_bad_grab_names_the_choices
  COMMAND inkshaped --config ${CLI_OUT}/bad_grab.conf --replay ${PROJECT_SOURCE_DIR}/data/traces/animal_blobs.hid.txt)
set_tests_properties(cli.daemon_bad_grab_names_the_choices PROPERTIES PASS_REGULAR_EXPRESSION "bad_grab.conf:1: grab needs on or off")
add_test(NAME cli.daemon_kiosk_config
  COMMAND inkshaped --config ${PROJECT_SOURCE_DIR}/data/kiosk.conf --export ${CLI_OUT}/kiosk --socket ${CLI_OUT}/kiosk.sock
          --replay ${PROJECT_SOURCE_DIR}/data/traces/animal_blobs.hid.txt --speed 0 --once)
add_test(NAME e2e.unreadable_tablet_names_the_fix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/unreadable_tablet.sh $<TARGET_FILE:inkshaped> ${CMAKE_CURRENT_BINARY_DIR}/e2e_unreadable)
add_test(NAME cli.daemon_missing_trace
  COMMAND inkshaped --replay ${CLI_OUT}/no-such-trace.hid.txt --socket ${CLI_OUT}/missing.sock)
set_tests_properties(cli.daemon_missing_trace PROPERTIES PASS_REGULAR_EXPRESSION "no-such-trace")

# The Blender add-on (blender/inkshape_live): its protocol decoder against the C++ encoder's frames
# (plain python3), then the add-on itself in Blender, headless (docs/blender.md).
add_executable(protocol_fixture blender/protocol_fixture.cpp)
target_link_libraries(protocol_fixture PRIVATE inkshape::daemon inkshape::core nlohmann_json::nlohmann_json inkshape_warnings)
find_package(Python3 COMPONENTS Interpreter)
set(BLENDER_OUT ${CMAKE_CURRENT_BINARY_DIR}/blender)
add_test(NAME blender.protocol_fixture COMMAND ${CMAKE_COMMAND} -E make_directory ${BLENDER_OUT}/wire)
add_test(NAME blender.protocol_fixture_write COMMAND protocol_fixture write ${SKETCHES}/circle.json ${BLENDER_OUT}/wire)
add_test(NAME blender.wire_decodes_the_cpp_frames
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/blender/wire_test.py ${PROJECT_SOURCE_DIR}/blender ${BLENDER_OUT}/wire)
add_test(NAME blender.cpp_decodes_the_wire_frames COMMAND protocol_fixture check ${BLENDER_OUT}/wire)
set_tests_properties(blender.protocol_fixture PROPERTIES FIXTURES_SETUP blender_dir)
set_tests_properties(blender.protocol_fixture_write PROPERTIES FIXTURES_SETUP blender_wire FIXTURES_REQUIRED blender_dir)
set_tests_properties(blender.wire_decodes_the_cpp_frames PROPERTIES FIXTURES_REQUIRED blender_wire FIXTURES_SETUP blender_viewer_frames)
set_tests_properties(blender.cpp_decodes_the_wire_frames PROPERTIES FIXTURES_REQUIRED blender_viewer_frames)
find_program(BLENDER blender)
if(BLENDER)
  # blender -b --factory-startup --python TEST -- ADDON BUILD WORK ...: the add-on installed from a zip
  # into WORK's own user scripts folder.
  function(blender_test name script)
    set(work ${BLENDER_OUT}/${name})
    add_test(NAME blender.${name}
      COMMAND ${CMAKE_COMMAND} -E env BLENDER_USER_SCRIPTS=${work}/scripts BLENDER_USER_CONFIG=${work}/config
              INKSHAPE_CLI=$<TARGET_FILE:inkshape>
              ${BLENDER} -b --factory-startup --python-exit-code 1 --python ${CMAKE_CURRENT_SOURCE_DIR}/blender/${script}
              -- ${PROJECT_SOURCE_DIR}/blender ${PROJECT_BINARY_DIR} ${work} ${ARGN})
    set_tests_properties(blender.${name} PROPERTIES TIMEOUT 240 FIXTURES_REQUIRED blender_dir
                         FAIL_REGULAR_EXPRESSION "FAILED:|Traceback")
  endfunction()
  blender_test(live live_test.py ${PROJECT_SOURCE_DIR}/data/traces/animal_blobs.hid.txt)
  blender_test(grease_pencil grease_pencil_test.py ${SKETCHES})
  blender_test(import import_test.py ${CMAKE_CURRENT_SOURCE_DIR}/data/sessions/lizard_tail.json)
  blender_test(faults faults_test.py ${PROJECT_SOURCE_DIR}/data/traces/animal_blobs.hid.txt)
endif()

# ctest starts the costliest tests first; a fresh tree has no timings yet, so the long ones say so
# (seconds on 2 cores), and the short ones fill the cores beside them.
set_tests_properties(e2e.demo_traces PROPERTIES COST 20)
set_tests_properties(e2e.embedding PROPERTIES COST 9)
if(XVFB_RUN)
  set_tests_properties(e2e.live_contour_oracle_bean e2e.live_contour_oracle_tilted_torus e2e.live_blobs e2e.live_contour_hand_drawn e2e.live_contour
                       PROPERTIES COST 2)
endif()
if(BLENDER)
  set_tests_properties(blender.live PROPERTIES COST 11)
  set_tests_properties(blender.faults PROPERTIES COST 7)
  set_tests_properties(blender.grease_pencil blender.import PROPERTIES COST 2)
endif()
