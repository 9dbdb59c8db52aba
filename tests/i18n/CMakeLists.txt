# The translations: lupdate finds nothing unfinished, vanished or
# obsolete in resources/translations, and the check fails on planted strings.
set(_lupdate $<TARGET_FILE:${QT_NS}::lupdate>)
add_test(NAME i18n.translations_complete
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/complete ${_lupdate})
add_test(NAME i18n.planted_strings_fail
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/planted_string.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/planted ${_lupdate})
