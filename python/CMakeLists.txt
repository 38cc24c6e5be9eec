# The Python module `fcstudy` (a front end over the library, like cli/),
# built for Debian's own python3 with Debian's pybind11; the tests are pytest
# files run by CTest.
pybind11_add_module(fcstudy_python MODULE fcstudy_module.cpp number_array.cpp grasp_arrays.cpp batch_path.cpp
                    grasp_files.cpp)
set_target_properties(fcstudy_python PROPERTIES OUTPUT_NAME fcstudy
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fcstudy_python PRIVATE fc)
install(TARGETS fcstudy_python LIBRARY DESTINATION ${FC_PYTHON_INSTALL_DIR} COMPONENT python)

if(FC_BUILD_TESTS)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};FCSTUDY_CLI=$<TARGET_FILE:fcstudy>;FC_REPO=${PROJECT_SOURCE_DIR}")
endif()
