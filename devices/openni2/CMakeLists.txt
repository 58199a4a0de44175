# OpenNI2 live cameras (Kinect v1, Xtion, Orbbec class), built when libopenni2 is found.
target_sources(bath_devices PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/openni2_camera.cpp)
# OpenNI's headers are not warning-clean: include them as system headers.
target_link_libraries(bath_devices PRIVATE PkgConfig::OPENNI2)
get_target_property(_oni_inc PkgConfig::OPENNI2 INTERFACE_INCLUDE_DIRECTORIES)
if(_oni_inc)
  target_include_directories(bath_devices SYSTEM PRIVATE ${_oni_inc})
endif()
