# The ROS 2 / DDS arm (Eclipse Cyclone DDS C API). devices/CMakeLists.txt adds this folder when
# Cyclone DDS is found. Types come from idlc without type information (NO_TYPE_INFO): ROS 2 Humble
# sends none and matches on the type name only.
idlc_generate(TARGET bath_dds_types
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/ros2_msgs.idl
  WARNINGS no-implicit-extensibility
  NO_TYPE_INFO)
# The generated C is compiled on its own, without the project's C++-only warning flags.
add_library(bath_dds_types_c OBJECT)
target_link_libraries(bath_dds_types_c PRIVATE bath_dds_types CycloneDDS::ddsc)
target_sources(bath_devices PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/dds_arm.cpp ${CMAKE_CURRENT_SOURCE_DIR}/dds_domain.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/ros2_camera.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ros2_image.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/ros2_plan_publisher.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ros2_type_hash.cpp
               $<TARGET_OBJECTS:bath_dds_types_c>)
target_include_directories(bath_devices PRIVATE $<TARGET_PROPERTY:bath_dds_types,INTERFACE_INCLUDE_DIRECTORIES>)
add_dependencies(bath_devices bath_dds_types_generate)
target_link_libraries(bath_devices PRIVATE CycloneDDS::ddsc)
