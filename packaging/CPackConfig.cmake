# CPack: a Debian package that works on a machine without the source tree. Besides the two programs it
# installs under /usr: the data the programs find beside them (share/bathassist, see data/CMakeLists.txt),
# the desktop entry and icon, manual pages, and /usr/share/doc/bathassist with a machine-readable
# copyright file and the changelog. Checked by packaging/check-deb.sh (label: package).
install(FILES ${CMAKE_CURRENT_LIST_DIR}/bathassist.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/bathassist.svg
        DESTINATION share/icons/hicolor/scalable/apps)

set(BATH_DOC_DIR share/doc/bathassist)
install(FILES ${CMAKE_CURRENT_LIST_DIR}/copyright ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${BATH_DOC_DIR})
# The guides keep their folder, so README.md's links to docs/ and the guides' images still work.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${BATH_DOC_DIR}/docs)

# Debian policy: the changelog of a native package is changelog.gz, compressed with gzip -9n.
find_program(BATH_GZIP gzip REQUIRED)
set(_changelog_gz ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
add_custom_command(OUTPUT ${_changelog_gz}
  COMMAND ${BATH_GZIP} -9n -c ${CMAKE_CURRENT_LIST_DIR}/changelog > ${_changelog_gz}
  DEPENDS ${CMAKE_CURRENT_LIST_DIR}/changelog VERBATIM)
set(_package_outputs ${_changelog_gz})
install(FILES ${_changelog_gz} DESTINATION ${BATH_DOC_DIR})

# Manual pages from the programs' own --help (help2man), so they cannot drift from the programs.
find_program(BATH_HELP2MAN help2man)
set(_manpages bathassist-cli)
if(BATH_BUILD_GUI)
  list(APPEND _manpages bathassist)
endif()
if(BATH_HELP2MAN)
  set(_name_bathassist-cli "headless sub-commands of bathassist: plan, fit, run, record, evaluate, report")
  set(_name_bathassist "plan and watch washing routines of an assistive bath robot")
  foreach(_program IN LISTS _manpages)
    set(_page ${CMAKE_CURRENT_BINARY_DIR}/man/${_program}.1.gz)
    add_custom_command(OUTPUT ${_page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
      COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/make-manpage.sh ${BATH_HELP2MAN} $<TARGET_FILE:${_program}>
              "${_name_${_program}}" ${CMAKE_CURRENT_LIST_DIR}/${_program}.h2m ${_page}
      DEPENDS ${_program} ${CMAKE_CURRENT_LIST_DIR}/make-manpage.sh ${CMAKE_CURRENT_LIST_DIR}/${_program}.h2m
      VERBATIM)
    list(APPEND _package_outputs ${_page})
    install(FILES ${_page} DESTINATION share/man/man1)
  endforeach()
else()
  message(WARNING "help2man not found: the package will have no manual pages (scripts/install-deps installs it)")
endif()
add_custom_target(bath_package_files ALL DEPENDS ${_package_outputs})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME bathassist)
set(CPACK_PACKAGE_VENDOR "bathassist")
# The project has no public address yet: the default is under the reserved .invalid domain, so it
# names nobody by mistake. Set a real one for a package that leaves this machine.
set(BATH_PACKAGE_CONTACT "bathassist developers <bathassist@bathassist.invalid>" CACHE STRING
    "Maintainer of the Debian package (name <address>)")
set(CPACK_PACKAGE_CONTACT "${BATH_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# The extended description; CPack puts the summary above it as the synopsis and indents it.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "bathassist lets a carer set up a washing routine for an assistive bath robot:
a body region, a washing path in a normalised square, sensitive areas to keep
away from, speed and repetitions. The path is fitted on the live point cloud of
the person; on Start an engine thread follows it with a navigation-function
controller, maps every point onto the body surface through the depth image and
streams 6-D poses to the arm, with a Stop button that always works.
.
The package holds the desktop program (bathassist), the headless command line
(bathassist-cli), a simulated camera with a seated person, a simulated arm, a
ROS 2 / DDS arm link, example routines and the carer's and researcher's guides.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# What shlibdeps cannot see: Qt loads these as plugins or data at run time. Without them the program
# still runs, so they are recommended: the SVG plugins draw the window icon, Qt's own translations
# put its dialog buttons in Greek, German or Italian, and Mesa's drivers render the 3-D view.
if(BATH_BUILD_GUI)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libqt6svg6, qt6-translations-l10n, libgl1-mesa-dri")
endif()
# Debian wants 0755 directories whatever the builder's umask is.
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR}/packages)
set(CPACK_STRIP_FILES ON)
include(CPack)
