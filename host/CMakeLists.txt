# The host side, one static library per role (docs/architecture.md, "Host"). Each folder sees only
# its own headers and those of the folders it links, so an include across the rule fails to
# compile (tests/host/layering):
#   hid <- pen <- {hidapi | evdev | serial} ; evdev <- recordings ; {hidapi, evdev, serial} <- tablets ;
#   all of them <- daemon
# hid/ is the HID report language every source speaks (descriptors, layouts, decoded reports);
# pen/ is the source-independent pen path; hidapi/, evdev/ and serial/ are the sources, which
# never see each other; recordings/ reads and writes traces (evemu and evdev-dump ones through
# evdev's own translation); tablets/ opens a tablet by the kind of its path; daemon/ is the
# modelling daemon and its viewers.
# inkshape::host is the pen path with every source but the hidapi device (for tools and tests).

# inkshape_host_folder(NAME SOURCES ... [PUBLIC targets...] [PRIVATE targets...])
function(inkshape_host_folder name)
  cmake_parse_arguments(F "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target inkshape_host_${name})
  add_library(${target} STATIC ${F_SOURCES})
  add_library(inkshape::host_${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(${target} PUBLIC ${F_PUBLIC} PRIVATE inkshape_warnings ${F_PRIVATE})
endfunction()

set(INKSHAPE_UDEV_RULES ${INKSHAPE_SOURCE_DATA_DIR}/udev/70-inkshape-tablets.rules)
include(GNUInstallDirs)
add_subdirectory(hid)
add_subdirectory(pen)
add_subdirectory(hidapi)
add_subdirectory(evdev)
add_subdirectory(serial)
add_subdirectory(recordings)
add_subdirectory(tablets)
add_subdirectory(daemon)

add_library(inkshape_host INTERFACE)
add_library(inkshape::host ALIAS inkshape_host)
target_link_libraries(inkshape_host INTERFACE inkshape::host_pen inkshape::host_evdev inkshape::host_serial
  inkshape::host_recordings)

# Running without root: the udev rule that opens pen tablets to the logged-in user, and the
# daemon as a systemd user service (README, "Using a real tablet").
install(FILES ${INKSHAPE_UDEV_RULES} DESTINATION lib/udev/rules.d)
# The unit names the installed daemon: made at install time, so `cmake --install --prefix P` (and
# DESTDIR) point it at P/bin/inkshaped.
install(CODE "
  set(INKSHAPE_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(INKSHAPE_DOCDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}\")
  configure_file(\"${INKSHAPE_SOURCE_DATA_DIR}/systemd/inkshaped.service.in\"
                 \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/user/inkshaped.service\" @ONLY)
  message(STATUS \"Installing: \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/user/inkshaped.service\")")
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
