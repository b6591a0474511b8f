# libFuzzer targets (configure with the `fuzz` preset: clang, -fsanitize=fuzzer,address,undefined).
# Run e.g. `build-fuzz/tests/fuzz/report_descriptor_fuzz -runs=1000000 tests/fuzz/corpus/descriptor`.
set(INKSHAPE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

function(inkshape_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${INKSHAPE_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${INKSHAPE_FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE ${ARGN} inkshape_warnings)
endfunction()

inkshape_fuzzer(report_descriptor_fuzz inkshape::host)
inkshape_fuzzer(trace_reader_fuzz inkshape::replay)
inkshape_fuzzer(protocol_fuzz inkshape::protocol)
inkshape_fuzzer(sketch_completion_fuzz inkshape::core)
inkshape_fuzzer(serial_frame_fuzz inkshape::device_proto)
