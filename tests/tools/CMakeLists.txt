# Helper programs that tests run as separate processes.
if(BATH_HAVE_DDS)
  # The DDS peer: its own IDL of geometry_msgs/PoseStamped, plain C, no project code.
  idlc_generate(TARGET bath_dds_peer_types
    FILES ${CMAKE_CURRENT_SOURCE_DIR}/peer_pose_stamped.idl
    WARNINGS no-implicit-extensibility
    NO_TYPE_INFO)
  add_executable(bath_dds_peer ${CMAKE_CURRENT_SOURCE_DIR}/dds_peer.c)
  target_link_libraries(bath_dds_peer PRIVATE bath_dds_peer_types CycloneDDS::ddsc m)
  if(TARGET bath_fault_tests)
    target_compile_definitions(bath_fault_tests PRIVATE BATH_DDS_PEER_PATH="$<TARGET_FILE:bath_dds_peer>")
    add_dependencies(bath_fault_tests bath_dds_peer)
  endif()
endif()

if(BATH_HAVE_DDS)
  # The ROS 2 camera peer: its own IDL of sensor_msgs/Image, CameraInfo and nav_msgs/Path.
  idlc_generate(TARGET bath_dds_camera_peer_types
    FILES ${CMAKE_CURRENT_SOURCE_DIR}/peer_camera.idl
    WARNINGS no-implicit-extensibility
    NO_TYPE_INFO)
  add_executable(bath_dds_camera_peer ${CMAKE_CURRENT_SOURCE_DIR}/dds_camera_peer.c)
  target_link_libraries(bath_dds_camera_peer PRIVATE bath_dds_camera_peer_types CycloneDDS::ddsc)
  if(TARGET bath_fault_tests)
    target_compile_definitions(bath_fault_tests PRIVATE
      BATH_DDS_CAMERA_PEER_PATH="$<TARGET_FILE:bath_dds_camera_peer>")
    add_dependencies(bath_fault_tests bath_dds_camera_peer)
  endif()
  # The GUI test of the plan for RViz2 listens with the same peer.
  if(TARGET gui_ros2_plan_test)
    target_compile_definitions(gui_ros2_plan_test PRIVATE
      BATH_DDS_CAMERA_PEER_PATH="$<TARGET_FILE:bath_dds_camera_peer>")
    add_dependencies(gui_ros2_plan_test bath_dds_camera_peer)
  endif()
endif()

# The picture of docs/self-filter.md (run by hand: build-ci/tests/tools/bath_self_filter_picture OUT.png).
add_executable(bath_self_filter_picture ${CMAKE_CURRENT_SOURCE_DIR}/self_filter_picture.cpp)
target_link_libraries(bath_self_filter_picture PRIVATE bath::engine bath::devices opencv_core opencv_imgcodecs)

# The picture of the limb section in docs/researcher-guide.md (run by hand:
# build-ci/tests/tools/bath_limbs_picture CAMERA OUT.png [REGION...]).
add_executable(bath_limbs_picture ${CMAKE_CURRENT_SOURCE_DIR}/limbs_picture.cpp)
target_link_libraries(bath_limbs_picture PRIVATE bath::engine bath::devices opencv_core opencv_imgproc opencv_imgcodecs)

# The limb presets' figures over a run of simulated frames (run by hand:
# build-ci/tests/tools/bath_limbs_figures CAMERA FRAMES [--detail] [PRESET...]).
add_executable(bath_limbs_figures ${CMAKE_CURRENT_SOURCE_DIR}/limbs_figures.cpp)
target_link_libraries(bath_limbs_figures PRIVATE bath::engine bath::devices)

# Row [E] of the bench alone, for profiling the self-filter (run by hand).
add_executable(bath_self_filter_bench ${CMAKE_CURRENT_SOURCE_DIR}/self_filter_bench.cpp
               ${PROJECT_SOURCE_DIR}/app/cli/bench_self_filter.cpp)
target_include_directories(bath_self_filter_bench PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(bath_self_filter_bench PRIVATE bath::engine bath::devices)
