# bath_devices: cameras and arms behind small interfaces (simulated, recorded, live, network).
# Every .cpp directly in this folder belongs to it; optional back ends live in sub-folders.
file(GLOB BATH_DEVICES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bath_devices STATIC ${BATH_DEVICES_SOURCES})
add_library(bath::devices ALIAS bath_devices)
target_include_directories(bath_devices PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(bath_devices PUBLIC bath::engine Threads::Threads
                      PRIVATE bath::options opencv_core opencv_imgproc opencv_imgcodecs)

if(BATH_HAVE_OPENNI2 AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/openni2/CMakeLists.txt)
  add_subdirectory(openni2)
endif()
if(BATH_HAVE_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()
target_compile_definitions(bath_devices PUBLIC
  BATH_HAVE_OPENNI2=$<BOOL:${BATH_HAVE_OPENNI2}> BATH_HAVE_DDS=$<BOOL:${BATH_HAVE_DDS}>)
# sim:back finds its body mesh in the data staged beside the build's programs (data/CMakeLists.txt):
# stage it whenever the devices are built.
add_dependencies(bath_devices bath_data)
# Sessions database (SessionStore / SessionReader): the SQLite C API, found in cmake/BathDependencies.cmake.
target_link_libraries(bath_devices PRIVATE SQLite::SQLite3)
# The arm's URDF (devices/robot_model.cpp): urdfdom, found in cmake/BathDependencies.cmake.
target_link_libraries(bath_devices PRIVATE PkgConfig::URDFDOM)
