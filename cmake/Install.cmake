# `cmake --install build --prefix PREFIX` and `make package` (a .deb through CPack): README,
# Install. The executable carries its shaders, presets and lesson chapters; beside it go the
# one file it reads at run time, the font (found relative to the executable:
# render::fontSearchPath), the lesson files as a teacher's starting point, and what a Linux
# desktop lists it by: a desktop entry, icons, AppStream metainfo and a man page.
include(GNUInstallDirs)
set(GIMBAL_APP_ID io.github.gimballab.GimbalLab)
set(LINUX_ASSETS ${PROJECT_SOURCE_DIR}/assets/linux)
set(GIMBAL_DATADIR ${CMAKE_INSTALL_DATADIR}/gimbal-lab)
set(GIMBAL_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)  # Debian's fonts-dejavu-core
set(GIMBAL_INSTALL_OUT ${PROJECT_BINARY_DIR}/install-files)

install(TARGETS gimbal-lab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${GIMBAL_FONT} DESTINATION ${GIMBAL_DATADIR}/fonts)
install(FILES /usr/share/doc/fonts-dejavu-core/copyright DESTINATION ${GIMBAL_DATADIR}/fonts
        RENAME DejaVuSans.copyright)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/lessons/ DESTINATION ${GIMBAL_DATADIR}/lessons
        FILES_MATCHING PATTERN "*.toml")
install(FILES ${PROJECT_SOURCE_DIR}/docs/lessons.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/gimbal-lab)
install(FILES ${LINUX_ASSETS}/${GIMBAL_APP_ID}.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(${LINUX_ASSETS}/${GIMBAL_APP_ID}.metainfo.xml
               ${GIMBAL_INSTALL_OUT}/${GIMBAL_APP_ID}.metainfo.xml @ONLY)
install(FILES ${GIMBAL_INSTALL_OUT}/${GIMBAL_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${LINUX_ASSETS}/${GIMBAL_APP_ID}.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# Made at build time by two small Debian tools, which `make package` and `make test` install
# (`make run` does not need them): the PNG icons by rsvg-convert (librsvg2-bin) from the SVG,
# the man page by help2man from `gimbal-lab --help` and assets/linux/gimbal-lab.h2m.
# The install tests (tests/install) need both.
if(BUILD_TESTING)
  set(INSTALL_TOOLS_REQUIRED REQUIRED)
endif()
find_program(RSVG_CONVERT rsvg-convert ${INSTALL_TOOLS_REQUIRED})
find_program(HELP2MAN help2man ${INSTALL_TOOLS_REQUIRED})
set(GIMBAL_INSTALL_GENERATED)
if(RSVG_CONVERT)
  foreach(size 48 64 128 256)
    set(png ${GIMBAL_INSTALL_OUT}/icons/${size}/${GIMBAL_APP_ID}.png)
    add_custom_command(
      OUTPUT ${png}
      COMMAND ${RSVG_CONVERT} -w ${size} -h ${size} -o ${png} ${LINUX_ASSETS}/${GIMBAL_APP_ID}.svg
      DEPENDS ${LINUX_ASSETS}/${GIMBAL_APP_ID}.svg
      COMMENT "Rendering the ${size}×${size} icon"
      VERBATIM)
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
    list(APPEND GIMBAL_INSTALL_GENERATED ${png})
  endforeach()
else()
  message(STATUS "rsvg-convert not found (librsvg2-bin): the install has the SVG icon only")
endif()
if(HELP2MAN)
  set(man ${GIMBAL_INSTALL_OUT}/gimbal-lab.1)
  add_custom_command(
    OUTPUT ${man}.gz
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --locale=C.UTF-8 --include=${LINUX_ASSETS}/gimbal-lab.h2m
            --output=${man} $<TARGET_FILE:gimbal-lab>
    COMMAND gzip -9nf ${man}
    DEPENDS gimbal-lab ${LINUX_ASSETS}/gimbal-lab.h2m
    COMMENT "Writing the man page"
    VERBATIM)
  install(FILES ${man}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  list(APPEND GIMBAL_INSTALL_GENERATED ${man}.gz)
else()
  message(STATUS "help2man not found: the install has no man page")
endif()
add_custom_target(install-files ALL DEPENDS ${GIMBAL_INSTALL_GENERATED})

# The .deb: its dependencies are Debian's package names, those of the libraries the
# executable links found by dpkg-shlibdeps, and the GL libraries it opens with dlopen (GLX
# through GLFW, OSMesa, EGL) with Mesa's drivers.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gimbal-lab)
set(CPACK_PACKAGE_VENDOR "Gimbal Lab")
set(CPACK_PACKAGE_CONTACT "The Gimbal Lab developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "lab for rotations, Euler angles, quaternions and gimbal lock")
set(CPACK_PACKAGE_DESCRIPTION "\
Gimbal Lab teaches rotations and gimbal lock in a window: a biplane gunner's mount,
Euler angles in all twelve sequences, rate kinematics, quaternion attitude control,
interpolation and inertial platforms, with lesson steps; its command line converts
rotations, runs the simulations and renders pictures and animated GIFs.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION education)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1, libosmesa6, libegl1, libgl1-mesa-dri")
include(CPack)
