# The two executables: bathassist (GUI) and bathassist-cli (headless subcommands).
# CLI subcommands register themselves: each app/cli/cmd_*.cpp adds one.
file(GLOB BATH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(bathassist-cli ${BATH_CLI_SOURCES})
target_link_libraries(bathassist-cli PRIVATE bath::engine bath::devices bath::options ${BATH_PCL_TARGETS}
                      opencv_core opencv_imgcodecs CLI11::CLI11)
target_include_directories(bathassist-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bathassist-cli PRIVATE BATH_VERSION="${PROJECT_VERSION}")

if(BATH_BUILD_GUI)
# The GUI's command line is a library of its own so that its test can parse without a window.
add_library(bath_gui_command_line STATIC ${CMAKE_CURRENT_SOURCE_DIR}/gui/command_line.cpp)
target_include_directories(bath_gui_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bath_gui_command_line PUBLIC Qt6::Core PRIVATE bath::options)
file(GLOB BATH_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
list(FILTER BATH_GUI_SOURCES EXCLUDE REGEX "/command_line\\.cpp$")
qt_add_executable(bathassist ${BATH_GUI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/bathassist.qrc)
set_target_properties(bathassist PROPERTIES AUTOMOC ON AUTORCC ON)
target_link_libraries(bathassist PRIVATE bath::widgets bath::options bath_gui_command_line)
target_compile_definitions(bathassist PRIVATE BATH_VERSION="${PROJECT_VERSION}")
install(TARGETS bathassist RUNTIME DESTINATION bin)
endif()

install(TARGETS bathassist-cli RUNTIME DESTINATION bin)

# Bash completion of bathassist-cli, written by the program itself from its option tables, so it
# always offers exactly the options the parser accepts.
set(BATH_CLI_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/bathassist-cli.bash)
add_custom_command(OUTPUT ${BATH_CLI_COMPLETION}
  COMMAND bathassist-cli completion bash --out ${BATH_CLI_COMPLETION}
  DEPENDS bathassist-cli
  COMMENT "Generating the bash completion of bathassist-cli"
  VERBATIM)
add_custom_target(bathassist-cli-completion ALL DEPENDS ${BATH_CLI_COMPLETION})
install(FILES ${BATH_CLI_COMPLETION} DESTINATION share/bash-completion/completions RENAME bathassist-cli)
