# Finds every third-party dependency once, from Debian packages, and works around the
# Debian VTK 9.1 / PCL 1.13 packaging: VTK's Qt support there is built against Qt5, and PCL's
# exported targets would drag libQt5 into a Qt6 program.
find_package(Threads REQUIRED)
# The command-line parser of bathassist-cli (header-only; Debian libcli11-dev).
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
if(BATH_BUILD_GUI)
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Sql Test LinguistTools)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonTransforms FiltersSources FiltersCore
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle InteractionWidgets)
set(BATH_VTK_TARGETS
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonTransforms
  VTK::FiltersSources VTK::FiltersCore VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingFreeType VTK::RenderingAnnotation VTK::InteractionStyle VTK::InteractionWidgets)
endif()

find_package(PCL 1.10 QUIET REQUIRED COMPONENTS common filters features search kdtree sample_consensus segmentation io)
set(BATH_PCL_TARGETS pcl_common pcl_filters pcl_features pcl_search pcl_kdtree pcl_sample_consensus
                     pcl_segmentation)
# Strip the Qt5 VTK module from every PCL target's link interface (pcl_2d included: others link it).
foreach(_t IN ITEMS ${BATH_PCL_TARGETS} pcl_2d pcl_io pcl_io_ply pcl_octree pcl_ml)
  if(TARGET ${_t})
    get_target_property(_libs ${_t} INTERFACE_LINK_LIBRARIES)
    if(_libs)
      list(FILTER _libs EXCLUDE REGEX "GUISupportQt|RenderingQt|ViewsQt")
      set_target_properties(${_t} PROPERTIES INTERFACE_LINK_LIBRARIES "${_libs}")
    endif()
  endif()
endforeach()

find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  set(BATH_HAVE_DDS ON)
else()
  set(BATH_HAVE_DDS OFF)
  message(STATUS "Cyclone DDS not found: the ROS 2 / DDS arm is not built")
endif()

find_package(PkgConfig QUIET)
set(BATH_HAVE_OPENNI2 OFF)
if(PkgConfig_FOUND)
  pkg_check_modules(OPENNI2 QUIET IMPORTED_TARGET libopenni2)
  if(OPENNI2_FOUND)
    set(BATH_HAVE_OPENNI2 ON)
  endif()
endif()

# The arm's links for the simulated camera and the self-filter: URDF read with urdfdom (Debian
# liburdfdom-dev); linked into bath_devices only.
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

find_package(SQLite3 QUIET)
find_package(GTest QUIET)
find_package(benchmark QUIET)
