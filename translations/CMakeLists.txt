# Translations: translations/bathassist_<lang>.ts are compiled to .qm and embedded in the
# executable under :/i18n, then loaded at start from the system locale.
set(BATH_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/bathassist_el.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/bathassist_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/bathassist_it.ts
  CACHE INTERNAL "Translation sources")

function(bath_attach_translations target)
  file(GLOB _tr_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h
       ${PROJECT_SOURCE_DIR}/app/gui/*.cpp)
  qt_add_translations(${target}
    TS_FILES ${BATH_TS_FILES}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete -locations none
    SOURCES ${_tr_sources})
endfunction()
