# Scenario decoding, the tick loop, CVODE, the HDF5 log; and the thin b747sim executable.
b747_library(b747_app app)
# zlib (a dependency of HDF5's deflate filter anyway): the log encodes its chunks itself.
find_package(ZLIB REQUIRED)
target_link_libraries(b747_app PUBLIC b747_aircraft b747_control b747_fdi yaml-cpp::yaml-cpp
                      SUNDIALS::cvode SUNDIALS::nvecserial ${HDF5_C_LIBRARIES}
                      PRIVATE ZLIB::ZLIB)
target_include_directories(b747_app PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(b747_app PRIVATE B747SIM_VERSION="${PROJECT_VERSION}"
                           B747SIM_GIT_COMMIT="${B747SIM_GIT_COMMIT}")

add_executable(b747sim src/main.cpp)
target_link_libraries(b747sim PRIVATE b747_app CLI11::CLI11 b747_options)
