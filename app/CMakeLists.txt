# Scenario decoding, the tick loop, CVODE, the HDF5 log; and the thin b747sim executable.
b747_library(b747_app app)
# zlib (a dependency of HDF5's deflate filter anyway): the log encodes its chunks itself.
find_package(ZLIB REQUIRED)
target_link_libraries(b747_app PUBLIC b747_aircraft b747_control b747_fdi yaml-cpp::yaml-cpp
                      SUNDIALS::cvode SUNDIALS::nvecserial ${HDF5_C_LIBRARIES}
                      PRIVATE ZLIB::ZLIB)
target_include_directories(b747_app PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(b747_app PRIVATE B747SIM_VERSION="${PROJECT_VERSION}")
# The git commit goes into --version and every log; looked up at every build.
set(git_commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h)
add_custom_target(b747_git_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${git_commit_header}
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write_git_commit.cmake
                  BYPRODUCTS ${git_commit_header} VERBATIM)
add_dependencies(b747_app b747_git_commit)
target_include_directories(b747_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(b747sim src/main.cpp)
target_link_libraries(b747sim PRIVATE b747_app CLI11::CLI11 b747_options)
