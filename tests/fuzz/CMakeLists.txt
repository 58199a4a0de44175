# libFuzzer targets, one per parser of outside data (tests/fuzz/NAME_fuzz.cpp), with their seed
# corpora in corpus/NAME/. Built only with -DBATH_FUZZ=ON and clang (the "fuzz" preset);
# scripts/fuzz builds and runs them all.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BATH_FUZZ needs clang with libFuzzer (cmake --preset fuzz); compiler is ${CMAKE_CXX_COMPILER_ID}")
endif()

# The libraries the parsers live in get coverage instrumentation and the sanitizers too, so the
# fuzzer is guided through the parsers themselves and catches their memory errors, not only the
# harness's.
set(BATH_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
foreach(_lib IN ITEMS bath_engine bath_devices)
  target_compile_options(${_lib} PRIVATE -fsanitize=fuzzer-no-link ${BATH_FUZZ_FLAGS})
endforeach()
if(TARGET bath_dds_types_c)
  target_compile_options(bath_dds_types_c PRIVATE -fsanitize=fuzzer-no-link ${BATH_FUZZ_FLAGS})
endif()

file(GLOB BATH_FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
set(BATH_FUZZ_TARGETS)
foreach(_src IN LISTS BATH_FUZZERS)
  get_filename_component(_name ${_src} NAME_WE)
  # The DDS decoder exists only where Cyclone DDS was found.
  if((_name STREQUAL "dds_pose_fuzz" OR _name STREQUAL "ros2_image_fuzz") AND NOT BATH_HAVE_DDS)
    continue()
  endif()
  add_executable(${_name} ${_src})
  target_compile_options(${_name} PRIVATE -fsanitize=fuzzer ${BATH_FUZZ_FLAGS})
  target_link_options(${_name} PRIVATE -fsanitize=fuzzer ${BATH_FUZZ_FLAGS})
  target_link_libraries(${_name} PRIVATE bath::engine bath::devices bath::options)
  if(_name STREQUAL "dds_pose_fuzz" OR _name STREQUAL "ros2_image_fuzz")
    target_link_libraries(${_name} PRIVATE CycloneDDS::ddsc)
  endif()
  list(APPEND BATH_FUZZ_TARGETS ${_name})
endforeach()
# `cmake --build --preset fuzz --target bath_fuzzers` builds exactly these.
add_custom_target(bath_fuzzers DEPENDS ${BATH_FUZZ_TARGETS})
