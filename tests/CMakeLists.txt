# Test suite. Labels: unit (GoogleTest, engine/devices), fault (safety fault injection),
# gui (Qt Test on the offscreen platform), render (VTK under Xvfb), cli (the command line), package.
# Every file in a label's folder is picked up; adding a test never needs this file edited.
include(GoogleTest)

set(BATH_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_library(bath_test_support INTERFACE)
target_compile_definitions(bath_test_support INTERFACE
  BATH_SHARED_DATA_DIR="${BATH_SHARED_DATA_DIR}" BATH_TEST_DATA_DIR="${BATH_TEST_DATA_DIR}"
  BATH_CLI_PATH="$<TARGET_FILE:bathassist-cli>")
target_include_directories(bath_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

function(bath_gtest_suite name label folder)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(${name} ${_src})
  target_link_libraries(${name} PRIVATE bath::engine bath::devices bath::options bath_test_support
                        GTest::gtest GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_MODE PRE_TEST
                       DISCOVERY_TIMEOUT 60)
endfunction()

bath_gtest_suite(bath_unit_tests unit unit opencv_core opencv_imgcodecs SQLite::SQLite3)
bath_gtest_suite(bath_fault_tests fault fault)

if(BATH_BUILD_GUI)
# Qt Test programs: one executable per file.
file(GLOB BATH_GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*_test.cpp)
foreach(_src IN LISTS BATH_GUI_TESTS)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(gui_${_name} ${_src})
  set_target_properties(gui_${_name} PROPERTIES AUTOMOC ON)
  target_link_libraries(gui_${_name} PRIVATE bath::widgets bath::options bath_test_support Qt6::Test
                        bath_gui_command_line)
  # The GUI program itself, for tests that run (and kill) it.
  target_compile_definitions(gui_${_name} PRIVATE BATH_GUI_PATH="$<TARGET_FILE:bathassist>")
  add_dependencies(gui_${_name} bathassist)
  add_test(NAME gui_${_name} COMMAND gui_${_name})
  # Each test records its runs into its own sessions database, never the user's.
  set_tests_properties(gui_${_name} PROPERTIES LABELS gui TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;BATH_TEST_NO_DIALOGS=1;BATH_SESSIONS_DB=${CMAKE_CURRENT_BINARY_DIR}/gui_${_name}_sessions.db")
  if(_name MATCHES "kill")
    set_tests_properties(gui_${_name} PROPERTIES LABELS "gui;fault")
  endif()
endforeach()

# Render tests draw with real OpenGL (Mesa llvmpipe) inside their own Xvfb server.
find_program(XVFB_RUN xvfb-run REQUIRED)
file(GLOB BATH_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp)
foreach(_src IN LISTS BATH_RENDER_TESTS)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(render_${_name} ${_src})
  set_target_properties(render_${_name} PROPERTIES AUTOMOC ON)
  target_link_libraries(render_${_name} PRIVATE bath::widgets bath::options bath_test_support Qt6::Test)
  add_test(NAME render_${_name}
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:render_${_name}>)
  set_tests_properties(render_${_name} PROPERTIES LABELS render TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1;BATH_TEST_NO_DIALOGS=1;BATH_TEST_ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts;BATH_SESSIONS_DB=${CMAKE_CURRENT_BINARY_DIR}/render_${_name}_sessions.db")
endforeach()

# The app on a real desktop (Xvfb 1280x800 + openbox), driven with xdotool: STOP clicked while
# File > Save routine as... is open stops the arm within 1 s.
add_test(NAME render_desktop_stop
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/render/desktop_stop_check.py $<TARGET_FILE:bathassist>
                 ${CMAKE_BINARY_DIR}/test-artifacts)
set_tests_properties(render_desktop_stop PROPERTIES LABELS render TIMEOUT 300)

endif()

# Command-line tests: each tests/cli/*.sh runs with the CLI and data paths in its environment.
file(GLOB BATH_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(_src IN LISTS BATH_CLI_TESTS)
  get_filename_component(_name ${_src} NAME_WE)
  add_test(NAME cli_${_name} COMMAND bash ${_src})
  set_tests_properties(cli_${_name} PROPERTIES LABELS cli TIMEOUT 600
    ENVIRONMENT "BATH_CLI=$<TARGET_FILE:bathassist-cli>;BATH_SHARED_DATA_DIR=${BATH_SHARED_DATA_DIR};BATH_SOURCE_DIR=${PROJECT_SOURCE_DIR};BATH_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli-work;BATH_SESSIONS_DB=${CMAKE_CURRENT_BINARY_DIR}/cli_${_name}_sessions.db")
endforeach()
# options.sh starts the CLI about 150 times: 1 min on an idle machine, several under a loaded one.
if(TEST cli_options)
  set_tests_properties(cli_options PROPERTIES TIMEOUT 1200)
endif()

# Benchmarks (Google Benchmark): built, not run by ctest; see README "Benchmarks".
if(benchmark_FOUND)
  file(GLOB BATH_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(_src IN LISTS BATH_BENCHES)
    get_filename_component(_name ${_src} NAME_WE)
    add_executable(bench_${_name} ${_src})
    target_link_libraries(bench_${_name} PRIVATE bath::engine bath::devices bath_test_support benchmark::benchmark ${BATH_PCL_TARGETS})
  endforeach()
endif()
add_subdirectory(tools)

# libFuzzer targets (clang only): the "fuzz" preset and scripts/fuzz; see tests/fuzz/CMakeLists.txt.
option(BATH_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(BATH_FUZZ)
  add_subdirectory(fuzz)
endif()
