find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per library: tests/<lib>/*_test.cpp, so each folder owns its file list.
function(b747_tests lib)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${lib}_tests ${srcs})
  target_link_libraries(${lib}_tests PRIVATE b747_${lib} GTest::gtest_main b747_options)
  target_include_directories(${lib}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_compile_definitions(${lib}_tests PRIVATE
    B747SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" B747SIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${lib}_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

foreach(lib aircraft control fdi app)
  b747_tests(${lib})
endforeach()

add_subdirectory(bench)
add_subdirectory(python)
