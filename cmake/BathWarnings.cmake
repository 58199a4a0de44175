# Compiler warnings and sanitizers, applied to the project's own targets through bath_options.
add_library(bath_options INTERFACE)
add_library(bath::options ALIAS bath_options)
# -Wshadow=local and -Wno-psabi are GCC spellings that clang-14 only warns it does not know; clang's
# nearest check is -Wshadow-uncaptured-local (a local shadowing a local). The GCC line stays in its
# old order so that compiler-cache entries remain valid.
target_compile_options(bath_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual>
  $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>
  $<$<CXX_COMPILER_ID:Clang>:-Wshadow-uncaptured-local>)
if(BATH_WARNINGS_AS_ERRORS)
  target_compile_options(bath_options INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-Werror>)
endif()
if(BATH_SANITIZE)
  target_compile_options(bath_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                -fno-sanitize-recover=undefined)
  target_link_options(bath_options INTERFACE -fsanitize=address,undefined)
endif()
