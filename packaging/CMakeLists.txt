include(${CMAKE_CURRENT_SOURCE_DIR}/CPackConfig.cmake)
# The package test builds the .deb and checks what it holds (label: package).
add_test(NAME package_deb_contents
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-deb.sh ${CMAKE_BINARY_DIR} $<BOOL:${BATH_BUILD_GUI}>)
set_tests_properties(package_deb_contents PROPERTIES LABELS package TIMEOUT 600)
