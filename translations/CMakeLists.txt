# Translations: qt_add_translations runs lupdate/lrelease for the studio's user-visible strings
# (the main window, its docks and commands, and the map widgets), embedded under :/i18n.
file(GLOB PATROL_TRANSLATED_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/app/studio/*.cpp ${PROJECT_SOURCE_DIR}/app/studio/*.h
  ${PROJECT_SOURCE_DIR}/app/report/*.cpp ${PROJECT_SOURCE_DIR}/app/report/*.h
  ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h)
qt_add_translations(patrol_app
  TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/patrolstudio_es.ts
  SOURCES ${PATROL_TRANSLATED_SOURCES}
  RESOURCE_PREFIX /i18n)
