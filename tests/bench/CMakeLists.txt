# Benchmarks (Google Benchmark): each *_bench.cpp is one executable, run by tools/bench.sh.
find_package(benchmark REQUIRED)
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE b747_app benchmark::benchmark b747_options)
  target_compile_definitions(${name} PRIVATE B747SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
