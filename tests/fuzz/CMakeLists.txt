# The fuzz targets (docs/fuzzing.md), each built one of two ways:
# - with the `fuzz` preset (clang, INKSHAPE_BUILD_FUZZERS): a libFuzzer program with ASan and
#   UBSan, run by scripts/fuzz;
# - in every build with tests: NAME_replay, the same target with a small main that feeds it every
#   seed of its corpus and every saved regression input (tests/fuzz/regressions/NAME), as the
#   ctest fuzz.NAME. A target that stops compiling, or an old crash that comes back, fails CI
#   without clang.
# The seed corpora are written by make_corpus.py from tests/data and data/ (and by
# inkshape_fuzz_seeds, from the protocol and serial encoders): the ctest fuzz.corpus, which every
# fuzz.NAME requires, or scripts/fuzz.
set(INKSHAPE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
set(INKSHAPE_FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)

add_executable(inkshape_fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(inkshape_fuzz_seeds PRIVATE inkshape::protocol inkshape::device_proto inkshape_warnings)

if(INKSHAPE_BUILD_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME fuzz.corpus
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py --root ${PROJECT_SOURCE_DIR}
      --seeds $<TARGET_FILE:inkshape_fuzz_seeds> --out ${INKSHAPE_FUZZ_CORPUS})
  set_tests_properties(fuzz.corpus PROPERTIES FIXTURES_SETUP fuzz_corpus)
endif()

# inkshape_fuzzer(NAME CORPUS LIBS...): the target NAME.cpp, fed the seeds of corpus/CORPUS.
function(inkshape_fuzzer name corpus)
  if(INKSHAPE_BUILD_FUZZERS)
    add_executable(${name} ${name}.cpp)
    target_compile_options(${name} PRIVATE ${INKSHAPE_FUZZ_FLAGS})
    target_link_options(${name} PRIVATE ${INKSHAPE_FUZZ_FLAGS})
    set(target ${name})
  else()
    add_executable(${name}_replay ${name}.cpp fuzz_replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE Threads::Threads)
    add_test(NAME fuzz.${name}
      COMMAND ${name}_replay --timeout 120 ${INKSHAPE_FUZZ_CORPUS}/${corpus}
        ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set_tests_properties(fuzz.${name} PROPERTIES FIXTURES_REQUIRED fuzz_corpus)
    set(target ${name}_replay)
  endif()
  target_link_libraries(${target} PRIVATE ${ARGN} inkshape_warnings)
  target_compile_definitions(${target} PRIVATE INKSHAPE_FUZZ_QUIRKS_DIR="${INKSHAPE_SOURCE_DATA_DIR}/quirks")
endfunction()

inkshape_fuzzer(report_descriptor_fuzz descriptor inkshape::host)
inkshape_fuzzer(trace_reader_fuzz trace inkshape::replay)
inkshape_fuzzer(protocol_fuzz protocol inkshape::protocol)
inkshape_fuzzer(serial_frame_fuzz serial inkshape::device_proto)
inkshape_fuzzer(sketch_completion_fuzz sketch inkshape::core)
inkshape_fuzzer(contour_surface_fuzz contour inkshape::core)
inkshape_fuzzer(session_fuzz session inkshape::core)
inkshape_fuzzer(quirks_fuzz quirks inkshape::host)
inkshape_fuzzer(kiosk_config_fuzz kiosk inkshape::daemon)

# The replay driver fails a crash and a hang (and passes what is fine): a crash ends it by a
# signal, which ctest's WILL_FAIL does not invert, so `sh -c '! ...'` does.
if(NOT INKSHAPE_BUILD_FUZZERS)
  set(selftest ${CMAKE_CURRENT_SOURCE_DIR}/selftest)
  add_executable(replay_selftest_fuzz_replay replay_selftest_fuzz.cpp fuzz_replay_main.cpp)
  target_link_libraries(replay_selftest_fuzz_replay PRIVATE Threads::Threads inkshape_warnings)
  set(replay $<TARGET_FILE:replay_selftest_fuzz_replay>)
  add_test(NAME fuzz.replay_passes_what_is_fine COMMAND ${replay} ${selftest}/fine.txt)
  add_test(NAME fuzz.replay_fails_on_a_crash COMMAND sh -c "! \"$0\" \"$@\"" ${replay} ${selftest}/fine.txt
    ${selftest}/crash.txt)
  add_test(NAME fuzz.replay_fails_on_a_hang COMMAND sh -c "! \"$0\" \"$@\"" ${replay} --timeout 1 ${selftest}/hang.txt)
  add_test(NAME fuzz.replay_fails_on_a_missing_path COMMAND sh -c "! \"$0\" \"$@\"" ${replay} ${selftest}/nonexistent)
  set_tests_properties(fuzz.replay_fails_on_a_hang PROPERTIES PASS_REGULAR_EXPRESSION "TIMEOUT: .*hang.txt ran longer than 1 s")
endif()
