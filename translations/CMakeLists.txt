# Translations: qt_add_translations runs lupdate/lrelease for the studio's user-visible strings.
qt_add_translations(patrol_app
  TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/patrolstudio_es.ts
  RESOURCE_PREFIX /i18n)
