# What the programs ship with, staged in the build tree as it will be installed
# (share/patrolstudio beside bin/), so a program finds it relative to its executable (DataPaths).
set(PATROL_SHARE_DIR ${CMAKE_BINARY_DIR}/share/patrolstudio)
add_custom_target(patrol_stage_sample ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DDEST=${PATROL_SHARE_DIR}/samples/mesa
          -P ${PROJECT_SOURCE_DIR}/cmake/StageSample.cmake
  COMMENT "Staging the Mesa sample under share/patrolstudio"
  VERBATIM)
add_custom_target(patrol_stage_guide ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DDEST=${PATROL_SHARE_DIR}
          -P ${PROJECT_SOURCE_DIR}/cmake/StageUserGuide.cmake
  COMMENT "Staging the user guide (README and its screenshots) under share/patrolstudio"
  VERBATIM)

install(DIRECTORY ${PATROL_SHARE_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/patrolstudio)
install(FILES desktop/org.patrolstudio.PatrolStudio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES desktop/org.patrolstudio.PatrolStudio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES desktop/org.patrolstudio.PatrolStudio.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
