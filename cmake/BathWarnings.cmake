# Compiler warnings and sanitizers, applied to the project's own targets through bath_options.
add_library(bath_options INTERFACE)
add_library(bath::options ALIAS bath_options)
target_compile_options(bath_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor
   -Wcast-align -Woverloaded-virtual -Wno-psabi>)
if(BATH_WARNINGS_AS_ERRORS)
  target_compile_options(bath_options INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-Werror>)
endif()
if(BATH_SANITIZE)
  target_compile_options(bath_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                -fno-sanitize-recover=undefined)
  target_link_options(bath_options INTERFACE -fsanitize=address,undefined)
endif()
