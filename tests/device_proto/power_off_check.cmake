# The semihosting breakpoint (bkpt 0xab) that powers qemu's board off is in the emulator's image
# and not in the real board's, where no debugger would answer it.
#   cmake -DOBJDUMP=arm-none-eabi-objdump -DEMULATED=a.elf -DBOARD=b.elf -P power_off_check.cmake
foreach(image EMULATED BOARD)
  execute_process(COMMAND ${OBJDUMP} -d ${${image}} OUTPUT_VARIABLE code RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "${OBJDUMP} failed on ${${image}}")
  endif()
  string(REGEX MATCH "bkpt[ \t]+0x00ab" found "${code}")
  set(has_${image} "${found}")
endforeach()
if(NOT has_EMULATED)
  message(FATAL_ERROR "the emulator's image ${EMULATED} has no semihosting power-off")
endif()
if(has_BOARD)
  message(FATAL_ERROR "the real board's image ${BOARD} has the semihosting power-off")
endif()
message(STATUS "power-off: in the emulator's image, not in the board's")
