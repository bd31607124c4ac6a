# Python tests run with Debian's own interpreter, which has python3-h5py/numpy/matplotlib.
set(B747SIM_PYTHON /usr/bin/python3 CACHE FILEPATH "Debian's python3 with h5py, numpy, matplotlib")
file(GLOB pytests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(py ${pytests})
  get_filename_component(name ${py} NAME_WE)
  add_test(NAME python.${name} COMMAND ${B747SIM_PYTHON} -m unittest -v ${py}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT
                       "B747SIM=$<TARGET_FILE:b747sim>;B747SIM_BINARY_DIR=${PROJECT_BINARY_DIR};B747SIM_CACHE_DIR=${PROJECT_BINARY_DIR}/identification-cache")
endforeach()
