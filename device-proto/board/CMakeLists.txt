# The tablet firmware image for a board, built with the bare-metal toolchain
# (cmake --preset firmware; the host build builds it too when arm-none-eabi-g++ is found).
set(INKSHAPE_FLASH_LIMIT 16384 CACHE STRING "Flash budget of the firmware image, bytes")
set(INKSHAPE_RAM_LIMIT 4096 CACHE STRING "RAM budget of the firmware image (stack included), bytes")

# inkshape_firmware_image(TARGET EMULATED): the MPS2 AN386 image; EMULATED (qemu's board) adds the
# semihosting power-off that ends a run once the pen script is over, which a real board, with no
# debugger to answer it, would take as a fault.
function(inkshape_firmware_image target emulated)
  add_executable(${target}
    mps2_an386/startup.cpp
    mps2_an386/uart.cpp
    mps2_an386/main.cpp)
  set_target_properties(${target} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${target} PRIVATE inkshape::device_proto inkshape_warnings gcc)
  target_compile_options(${target} PRIVATE -ffreestanding)
  target_compile_definitions(${target} PRIVATE INKSHAPE_BOARD_EMULATED=${emulated})
  target_link_options(${target} PRIVATE
    -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386/mps2_an386.ld
    -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386/mps2_an386.ld)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DELF=$<TARGET_FILE:${target}>
            -DFLASH_LIMIT=${INKSHAPE_FLASH_LIMIT} -DRAM_LIMIT=${INKSHAPE_RAM_LIMIT}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware_size.cmake
    VERBATIM)
endfunction()

# The startup's memcpy and memset must not be turned back into calls to themselves.
set_source_files_properties(mps2_an386/startup.cpp PROPERTIES COMPILE_OPTIONS -fno-tree-loop-distribute-patterns)
inkshape_firmware_image(inkshape_firmware_mps2_an386 1)        # for qemu-system-arm (the tests boot it)
inkshape_firmware_image(inkshape_firmware_mps2_an386_board 0)  # for the real board
