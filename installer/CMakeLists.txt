include(GNUInstallDirs)
install(FILES rinscal.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES io.rinscal.RINScal.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/rinscal.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# Debian wants man pages compressed.
find_program(GZIP gzip REQUIRED)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/rinscal.1.gz
  COMMAND ${GZIP} -9 -n -c ${CMAKE_CURRENT_SOURCE_DIR}/rinscal.1 > ${CMAKE_CURRENT_BINARY_DIR}/rinscal.1.gz
  DEPENDS rinscal.1)
add_custom_target(rinscal_manpage ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/rinscal.1.gz)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rinscal.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

set(CPACK_PACKAGE_NAME rinscal)
set(CPACK_PACKAGE_VENDOR "RINScal")
set(CPACK_PACKAGE_CONTACT "RINScal developers <dev@rinscal.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Self-calibration workstation for dual-axis rotational INS")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The SQLite driver is a Qt plugin loaded at run time, invisible to shlibdeps.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt5sql5-sqlite")
include(CPack)
