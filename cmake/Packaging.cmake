# `cmake --install` and CPack (a .deb): the two programs, their private libraries (found through
# an $ORIGIN rpath, so the prefix can move), the staged share/patrolstudio, the desktop entry, the
# icon and the AppStream metainfo (resources/CMakeLists.txt). Translations are compiled into the
# programs (:/i18n).
set(PATROL_PRIVATE_LIBDIR ${CMAKE_INSTALL_LIBDIR}/patrolstudio)
set_target_properties(patrol patrol-studio PROPERTIES INSTALL_RPATH "$ORIGIN/../${PATROL_PRIVATE_LIBDIR}")
# RUNPATH is not transitive: each library finds its siblings beside itself.
set_target_properties(patrol_core patrol_render patrol_widgets patrol_report patrol_app PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS patrol patrol-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS patrol_core patrol_render patrol_widgets patrol_report patrol_app LIBRARY DESTINATION ${PATROL_PRIVATE_LIBDIR})

set(CPACK_PACKAGE_NAME patrolstudio)
set(CPACK_PACKAGE_VENDOR "PatrolStudio")
set(CPACK_PACKAGE_CONTACT "PatrolStudio developers <patrolstudio@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Plan coordinated, unpredictable police patrol routes with multi-agent RL")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_BINARY_DIR}/lib)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
