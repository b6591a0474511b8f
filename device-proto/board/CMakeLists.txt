# The tablet firmware image for a board, built with the bare-metal toolchain
# (cmake --preset firmware; the host build builds it too when arm-none-eabi-g++ is found).
set(INKSHAPE_FLASH_LIMIT 16384 CACHE STRING "Flash budget of the firmware image, bytes")
set(INKSHAPE_RAM_LIMIT 4096 CACHE STRING "RAM budget of the firmware image (stack included), bytes")

add_executable(inkshape_firmware_mps2_an386
  mps2_an386/startup.cpp
  mps2_an386/uart.cpp
  mps2_an386/main.cpp)
set_target_properties(inkshape_firmware_mps2_an386 PROPERTIES SUFFIX ".elf")
target_link_libraries(inkshape_firmware_mps2_an386 PRIVATE inkshape::device_proto inkshape_warnings gcc)
target_compile_options(inkshape_firmware_mps2_an386 PRIVATE -ffreestanding)
# The startup's memcpy and memset must not be turned back into calls to themselves.
set_source_files_properties(mps2_an386/startup.cpp PROPERTIES COMPILE_OPTIONS -fno-tree-loop-distribute-patterns)
target_link_options(inkshape_firmware_mps2_an386 PRIVATE
  -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386/mps2_an386.ld
  -Wl,-Map=$<TARGET_FILE_DIR:inkshape_firmware_mps2_an386>/inkshape_firmware_mps2_an386.map)
set_property(TARGET inkshape_firmware_mps2_an386 APPEND PROPERTY LINK_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386/mps2_an386.ld)
add_custom_command(TARGET inkshape_firmware_mps2_an386 POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DELF=$<TARGET_FILE:inkshape_firmware_mps2_an386>
          -DFLASH_LIMIT=${INKSHAPE_FLASH_LIMIT} -DRAM_LIMIT=${INKSHAPE_RAM_LIMIT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware_size.cmake
  VERBATIM)
