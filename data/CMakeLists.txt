# Read-only data the programs find at run time through devices/data_dir.h: share/bathassist beside the
# folder of the executable. The same files are staged into <build>/share/bathassist, so the programs in
# <build>/app and the tests in <build>/tests find them exactly as the installed ones are found in
# /usr/share/bathassist; nothing of the build machine's layout is compiled in.
set(BATH_STAGED_DATA_DIR ${CMAKE_BINARY_DIR}/share/bathassist)
set(_staged)

# Stages SOURCE as <staged>/SUBDIR/<name> at build time and installs it to share/bathassist/SUBDIR.
function(bath_data_file source subdir)
  get_filename_component(_name ${source} NAME)
  set(_out ${BATH_STAGED_DATA_DIR}/${subdir}/${_name})
  add_custom_command(OUTPUT ${_out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${BATH_STAGED_DATA_DIR}/${subdir}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${_out}
    DEPENDS ${source} VERBATIM)
  set(_staged ${_staged} ${_out} PARENT_SCOPE)
  install(FILES ${source} DESTINATION share/bathassist/${subdir})
endfunction()

# The body mesh of the default camera sim:back. Only this one of the shared third-party meshes is
# needed; its licence (CC BY 4.0) travels with it, and its credit is in the package's copyright file.
set(_mesh ${BATH_SHARED_DATA_DIR}/meshes/odedstein_human_man.obj)
if(EXISTS ${_mesh})
  bath_data_file(${_mesh} meshes)
  bath_data_file(${CMAKE_CURRENT_SOURCE_DIR}/meshes/odedstein_human_man.obj.license meshes)
else()
  message(WARNING "${_mesh} is missing: the camera sim:back will not start and the package lacks its body mesh "
                  "(set BATH_SHARED_DATA_DIR to the folder holding meshes/)")
endif()

# The simulated arm's links (collision shapes) for sim:* cameras and the self-filter.
bath_data_file(${CMAKE_CURRENT_SOURCE_DIR}/robot/bathassist_arm.urdf robot)

# Example routines of File > Open example and `bathassist-cli run --routine FILE`.
file(GLOB _examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.bathroutine)
foreach(_example IN LISTS _examples)
  bath_data_file(${_example} examples)
endforeach()

add_custom_target(bath_data ALL DEPENDS ${_staged})
