# bathassist: carer-facing planner and researcher's view for an assistive bath robot.
cmake_minimum_required(VERSION 3.22)
# C is enabled because VTK's MPI module (pulled in by PCL/VTK config files) probes it.
project(bathassist VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Washing-path planning on live depth data for an assistive bath robot")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(BATH_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(BATH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BATH_BUILD_TESTS "Build the test suite" ON)
option(BATH_BUILD_GUI "Build the Qt/VTK GUI (off: engine, devices and CLI only)" ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(BathDependencies)
include(BathWarnings)

enable_testing()

# Third-party data beside the project: the tests read it, and data/ takes the body mesh of sim:back from it.
set(BATH_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Third-party test data (shared/data)")

add_subdirectory(data)
add_subdirectory(engine)
add_subdirectory(devices)
if(BATH_BUILD_GUI)
  add_subdirectory(translations)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(BATH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(packaging)
