# `cmake --install` layout (GNUInstallDirs) and the CPack .deb (package `lineloc`). Included at the end of the
# top-level CMakeLists.txt, after the targets exist. The .deb is built with CMAKE_INSTALL_PREFIX=/usr
# (scripts/package.sh sets it), so the paths compiled into the binaries are the installed ones.

# The systemd snippet folders: systemd.pc's on this system when installing into /usr (Debian 12:
# /lib/systemd/system, /usr/lib/sysusers.d, /usr/lib/tmpfiles.d, /usr/lib/modules-load.d), else under the
# prefix, so that an install into /usr/local or a staging folder never writes outside it.
function(lineloc_systemd_dir out pc_variable fallback)
  set(dir "${CMAKE_INSTALL_PREFIX}/${fallback}")
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    pkg_get_variable(pc_dir systemd ${pc_variable})
    if(pc_dir)
      set(dir "${pc_dir}")
    else()
      set(dir "/usr/${fallback}")
    endif()
  endif()
  set(${out} "${dir}" PARENT_SCOPE)  # not cached: it follows CMAKE_INSTALL_PREFIX when that changes
endfunction()
lineloc_systemd_dir(LINELOC_SYSTEMD_UNIT_DIR systemdsystemunitdir lib/systemd/system)
lineloc_systemd_dir(LINELOC_SYSUSERS_DIR sysusersdir lib/sysusers.d)
lineloc_systemd_dir(LINELOC_TMPFILES_DIR tmpfilesdir lib/tmpfiles.d)
lineloc_systemd_dir(LINELOC_MODULES_LOAD_DIR modulesloaddir lib/modules-load.d)
set(LINELOC_CONF_DIR "${CMAKE_INSTALL_FULL_SYSCONFDIR}/lineloc")
set(LINELOC_DATA_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/lineloc")

# Binaries: the daemon only once daemon/main.cpp exists.
install(TARGETS lineloc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET linelocd)
  install(TARGETS linelocd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Units: the sources name /usr/bin and /etc; an install elsewhere gets its own paths.
foreach(unit linelocd.service linelocd.socket)
  file(READ "${PROJECT_SOURCE_DIR}/systemd/${unit}" text)
  string(REPLACE "/usr/bin/linelocd" "${CMAKE_INSTALL_FULL_BINDIR}/linelocd" text "${text}")
  string(REPLACE "/etc/lineloc/" "${LINELOC_CONF_DIR}/" text "${text}")
  string(REPLACE "file:/usr/share/doc/lineloc/" "file:${CMAKE_INSTALL_FULL_DOCDIR}/" text "${text}")
  file(GENERATE OUTPUT "${PROJECT_BINARY_DIR}/systemd/${unit}" CONTENT "${text}")
  install(FILES "${PROJECT_BINARY_DIR}/systemd/${unit}" DESTINATION "${LINELOC_SYSTEMD_UNIT_DIR}")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/systemd/linelocd.service"
                                                              "${PROJECT_SOURCE_DIR}/systemd/linelocd.socket")
install(FILES systemd/lineloc.sysusers DESTINATION "${LINELOC_SYSUSERS_DIR}" RENAME lineloc.conf)
install(FILES systemd/lineloc.tmpfiles DESTINATION "${LINELOC_TMPFILES_DIR}" RENAME lineloc.conf)
install(FILES systemd/lineloc.modules-load DESTINATION "${LINELOC_MODULES_LOAD_DIR}" RENAME lineloc.conf)

# The daemon's configuration: a copy of the hardware profile (a conffile in the .deb), once it is shipped.
set(LINELOC_CONFFILES "")
if(EXISTS "${PROJECT_SOURCE_DIR}/config/hardware.yaml")
  install(FILES config/hardware.yaml DESTINATION "${LINELOC_CONF_DIR}" RENAME linelocd.yaml)
  string(APPEND LINELOC_CONFFILES "${LINELOC_CONF_DIR}/linelocd.yaml\n")
endif()

# Shipped data, found by the installed binaries through LINELOC_INSTALLED_DATA (tools/default_paths.hpp):
# maps, cameras, classifier models with their licence notes, and the daemon's profiles.
foreach(folder maps cameras classifier)
  install(DIRECTORY "config/${folder}" DESTINATION "${LINELOC_DATA_INSTALL_DIR}" FILES_MATCHING
          PATTERN "*.yaml" PATTERN "README.md")
endforeach()
foreach(profile hardware sim replay)
  if(EXISTS "${PROJECT_SOURCE_DIR}/config/${profile}.yaml")
    install(FILES "config/${profile}.yaml" DESTINATION "${LINELOC_DATA_INSTALL_DIR}")
  endif()
endforeach()
# The browser interface's files (`lineloc ui`, tools/default_paths.hpp: <datadir>/lineloc/ui).
install(DIRECTORY ui/ DESTINATION "${LINELOC_DATA_INSTALL_DIR}/ui")
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The .deb. Depends come from dpkg-shlibdeps on the installed binaries (Debian 12's runtime libraries),
# plus systemd for the maintainer scripts (systemd-sysusers, systemd-tmpfiles).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME lineloc)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_PACKAGE_CONTACT "lineloc maintainers <lineloc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "stereo localization against a building line-drawing map (linelocd, lineloc)")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
       "linelocd localizes an outdoor robot from omnidirectional stereo (Bumblebee XB3 on a Biclops pan-tilt\n"
       "head) and CAN wheel odometry against a line-drawing map of building outlines, and serves poses on a\n"
       "UNIX socket. lineloc is its command-line client and the offline tools (map import, simulation,\n"
       "replay, evaluation).")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "systemd")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# RelWithDebInfo binaries carry ~150 MB of debug info; the package ships them stripped.
set(CPACK_STRIP_FILES ON)
set(lineloc_deb_scripts "")
foreach(script postinst prerm postrm)
  configure_file("${PROJECT_SOURCE_DIR}/packaging/deb/${script}" "${PROJECT_BINARY_DIR}/deb/${script}" @ONLY)
  list(APPEND lineloc_deb_scripts "${PROJECT_BINARY_DIR}/deb/${script}")
endforeach()
if(LINELOC_CONFFILES)
  file(WRITE "${PROJECT_BINARY_DIR}/deb/conffiles" "${LINELOC_CONFFILES}")
  list(APPEND lineloc_deb_scripts "${PROJECT_BINARY_DIR}/deb/conffiles")
else()
  file(REMOVE "${PROJECT_BINARY_DIR}/deb/conffiles")
endif()
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${lineloc_deb_scripts}")
include(CPack)
