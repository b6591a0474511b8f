# The host build cross-builds the firmware image too, as a project of its own with the bare-metal
# toolchain (the same as `cmake --preset firmware`), so the tests can boot it under qemu.
find_program(INKSHAPE_ARM_GXX arm-none-eabi-g++)
if(INKSHAPE_ARM_GXX)
  include(ExternalProject)
  set(INKSHAPE_FIRMWARE_ELF ${PROJECT_BINARY_DIR}/firmware/device-proto/board/inkshape_firmware_mps2_an386.elf)
  set(INKSHAPE_FIRMWARE_BOARD_ELF ${PROJECT_BINARY_DIR}/firmware/device-proto/board/inkshape_firmware_mps2_an386_board.elf)
  ExternalProject_Add(inkshape_firmware
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${PROJECT_BINARY_DIR}/firmware
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
               -DCMAKE_BUILD_TYPE=MinSizeRel -DINKSHAPE_WERROR=${INKSHAPE_WERROR}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${INKSHAPE_FIRMWARE_ELF} ${INKSHAPE_FIRMWARE_BOARD_ELF})
else()
  set(INKSHAPE_FIRMWARE_ELF "")
  message(STATUS "arm-none-eabi-g++ not found: the firmware image is not built (scripts/bootstrap installs it)")
endif()
