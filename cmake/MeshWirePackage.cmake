# Install rules (component "meshwire") and CPack's DEB generator: scripts/package builds
# meshwire_<version>_amd64.deb with both programs, the Python module, the bundled molar, a
# desktop entry, icon, MIME types and the meshwire-cli man page.
if(NOT TARGET meshwire-cli)
  return()
endif()
install(TARGETS meshwire-cli RUNTIME DESTINATION bin COMPONENT meshwire)
# The launcher in bin/ execs this one for every command but `info` on the native formats.
install(TARGETS meshwire-cli-full RUNTIME DESTINATION ${MESHWIRE_CLI_FULL_DIR} COMPONENT meshwire)
if(TARGET meshwire)
  install(TARGETS meshwire RUNTIME DESTINATION bin COMPONENT meshwire)
endif()
# The GUI finds these as ../share/meshwire beside its binary (app/CMakeLists.txt).
install(FILES resources/molar.off resources/molar.off.json DESTINATION share/meshwire
  COMPONENT meshwire)
install(FILES packaging/meshwire.desktop DESTINATION share/applications COMPONENT meshwire)
install(FILES packaging/meshwire.svg DESTINATION share/icons/hicolor/scalable/apps
  COMPONENT meshwire)
install(FILES packaging/meshwire-mime.xml DESTINATION share/mime/packages RENAME meshwire.xml
  COMPONENT meshwire)
install(FILES README.md DESTINATION share/doc/meshwire COMPONENT meshwire)
install(PROGRAMS examples/trace_features.py examples/vtk_pipeline.py
  DESTINATION share/doc/meshwire/examples COMPONENT meshwire)

find_program(MESHWIRE_HELP2MAN help2man)
if(MESHWIRE_HELP2MAN)
  set(man_page ${CMAKE_BINARY_DIR}/man/meshwire-cli.1)
  add_custom_command(OUTPUT ${man_page}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:meshwire-cli> -DOUT=${man_page}
      -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    DEPENDS meshwire-cli meshwire-cli-full ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    COMMENT "Generating the meshwire-cli man page")
  add_custom_target(meshwire_man_page ALL DEPENDS ${man_page}.gz)
  install(FILES ${man_page}.gz DESTINATION share/man/man1 COMPONENT meshwire)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME meshwire)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "MeshWire")
set(CPACK_PACKAGE_CONTACT "MeshWire developers <meshwire@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "trace feature lines on triangle meshes")
set(CPACK_PACKAGE_DESCRIPTION
  "MeshWire traces feature lines (fissures and margin lines on tooth scans, creases on CAD
parts) on triangle meshes with intelligent-scissors methods after Yoo & Ha (2005): a Qt
desktop application, the headless meshwire-cli, and the meshwire module for VTK's Python.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_CMAKE_PROJECTS "${CMAKE_BINARY_DIR};MeshWire;meshwire;/")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://localhost/meshwire")
# Shared-library dependencies from dpkg-shlibdeps (runtime packages: libvtk9.1, libqt6*);
# the Python module's needs by hand. Both programs are static with respect to MeshWire.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-vtk9, python3-numpy")
include(CPack)
