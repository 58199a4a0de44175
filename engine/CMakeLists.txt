# bath_engine: the method itself (paths, DMPs, controller, perception, streaming engine).
# Pure C++ with Eigen; no Qt. Every .cpp in this folder belongs to it.
file(GLOB BATH_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bath_engine STATIC ${BATH_ENGINE_SOURCES})
add_library(bath::engine ALIAS bath_engine)
target_include_directories(bath_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(bath_engine PUBLIC Eigen3::Eigen Threads::Threads PRIVATE bath::options)
