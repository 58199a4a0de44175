# bath_widgets: Qt6 Widgets + VTK views and panels of the main window.
file(GLOB BATH_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(bath_widgets STATIC ${BATH_WIDGETS_SOURCES})
add_library(bath::widgets ALIAS bath_widgets)
set_target_properties(bath_widgets PROPERTIES AUTOMOC ON)
target_include_directories(bath_widgets PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(bath_widgets
  PUBLIC bath::engine bath::devices Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts
  ${BATH_VTK_TARGETS}
  PRIVATE bath::options)
# Register VTK's object-factory overrides (OpenGL2 renderer, interaction styles, fonts).
vtk_module_autoinit(TARGETS bath_widgets MODULES ${BATH_VTK_TARGETS})
# The .qm translations live in the library's resources (:/i18n), so the app and the GUI tests have them.
bath_attach_translations(bath_widgets)
