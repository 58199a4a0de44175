include(${CMAKE_CURRENT_SOURCE_DIR}/CPackConfig.cmake OPTIONAL)
