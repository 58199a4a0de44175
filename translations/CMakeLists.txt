# Translations: translations/bathassist_<lang>.ts are compiled to .qm and embedded in the
# executable under :/i18n, then loaded at start from the system locale.
set(BATH_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/bathassist_el.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/bathassist_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/bathassist_it.ts
  CACHE INTERNAL "Translation sources")

# Qt's own dialogs (file dialog, message box buttons, text fields' menus) are translated by Qt's
# qtbase_<lang>.qm (Debian: qt6-translations-l10n), which has no Greek. qt_dialogs_el.ts holds the
# Greek of the strings of those dialogs the program shows; it is loaded when qtbase has no file for
# the language. lupdate never touches it (it is not one of BATH_TS_FILES).
set(BATH_QT_DIALOG_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/qt_dialogs_el.ts CACHE INTERNAL "Qt dialog translations")

function(bath_attach_translations target)
  set(_qms)
  foreach(_ts IN LISTS BATH_QT_DIALOG_TS_FILES)
    get_filename_component(_stem ${_ts} NAME_WE)
    set(_qm ${CMAKE_CURRENT_BINARY_DIR}/${_stem}.qm)
    add_custom_command(OUTPUT ${_qm} COMMAND Qt6::lrelease -silent ${_ts} -qm ${_qm} DEPENDS ${_ts} VERBATIM)
    list(APPEND _qms ${_qm})
  endforeach()
  qt_add_resources(${target} bath_qt_dialog_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR} FILES ${_qms})
  file(GLOB _tr_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h
       ${PROJECT_SOURCE_DIR}/app/gui/*.cpp)
  qt_add_translations(${target}
    TS_FILES ${BATH_TS_FILES}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete -locations none
    SOURCES ${_tr_sources})
endfunction()
