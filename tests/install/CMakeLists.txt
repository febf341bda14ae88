# The install and the .deb (cmake/Install.cmake): installed into a temporary prefix from this
# build, then run and validated there with Debian's own tools (desktop-file-utils,
# appstream, man-db, dpkg), which `make test` installs.
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate REQUIRED)
find_program(APPSTREAMCLI appstreamcli REQUIRED)
find_program(MAN_EXECUTABLE man REQUIRED)
find_program(DPKG_DEB dpkg-deb REQUIRED)
find_program(MAKE_EXECUTABLE make REQUIRED)  # the Makefile's package lists
gimbal_gtest(install_tests install SOURCES install_test.cpp LIBS gimbal_test_support)
target_compile_definitions(install_tests PRIVATE
  CMAKE_COMMAND="${CMAKE_COMMAND}"
  CPACK_COMMAND="${CMAKE_CPACK_COMMAND}"
  DESKTOP_FILE_VALIDATE="${DESKTOP_FILE_VALIDATE}"
  APPSTREAMCLI="${APPSTREAMCLI}"
  MAN_EXECUTABLE="${MAN_EXECUTABLE}"
  DPKG_DEB="${DPKG_DEB}"
  MAKE_EXECUTABLE="${MAKE_EXECUTABLE}"
  BUILD_DIR="${PROJECT_BINARY_DIR}"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOLDEN_DIR="${PROJECT_SOURCE_DIR}/screenshots")
add_dependencies(install_tests gimbal-lab install-files)
