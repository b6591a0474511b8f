# Builds one translation unit of tests/core/layering and checks the outcome:
#   cmake -DBUILD_DIR=... -DTARGET=... -DEXPECT=fail|pass [-DHEADER=...] -P layering.cmake
# A forbidden include must fail because its header is not visible to the folder (not for some
# other reason), and the control must build.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(EXPECT STREQUAL "pass")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${TARGET} should compile:\n${out}${err}")
  endif()
  return()
endif()
if(rc EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled: ${HEADER} is visible across the dependency rule")
endif()
string(FIND "${out}${err}" "${HEADER}: No such file" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${TARGET} failed for another reason than the missing header:\n${out}${err}")
endif()
message(STATUS "${TARGET}: ${HEADER} is not visible, as it must be")
