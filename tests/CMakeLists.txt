# The Catch2 suite: one file per unit it tests, all in one binary so that the
# exact-arithmetic fixtures are built once; CTest sees each TEST_CASE.
find_package(Catch2 REQUIRED)
include(Catch)

file(GLOB FC_TEST_SOURCES CONFIGURE_DEPENDS test_*.cpp)
add_executable(fc_tests catch_main.cpp ${FC_TEST_SOURCES})
target_link_libraries(fc_tests PRIVATE fc Catch2::Catch2)
target_compile_definitions(fc_tests PRIVATE FC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                            FC_REGRESSION_DIR="${CMAKE_SOURCE_DIR}/corpus/regression")
catch_discover_tests(fc_tests
  PROPERTIES ENVIRONMENT "FC_TEST_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data")

# The command line, end to end: exit statuses, all-or-nothing, --keep-going.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:fcstudy>
         ${CMAKE_CURRENT_SOURCE_DIR}/cli_data)
# Another project finds the installed library with find_package(fcstudy).
add_test(NAME install_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh
         ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME cli_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_sweep_test.sh $<TARGET_FILE:fcstudy>)
add_test(NAME cli_options COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_options_test.sh $<TARGET_FILE:fcstudy> ${CMAKE_CURRENT_SOURCE_DIR}/cli_data)
add_subdirectory(layers)
# House rules: no source cites a document the repository lacks; no library
# file over about 600 lines.
add_test(NAME house_rules COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/house_test.sh ${CMAKE_SOURCE_DIR})
# The 3D commands end to end: classify3d, corpus gen3d, bench3d.
add_test(NAME cli3d COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli3d_test.sh $<TARGET_FILE:fcstudy>)
# The mesh commands end to end: corpus3d objects, sample, triples.
add_test(NAME cli_mesh COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_mesh_test.sh $<TARGET_FILE:fcstudy>)
# Spatial fuzz campaigns end to end: fuzz --dim 3, resume, merge, report.
add_test(NAME cli3d_fuzz COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli3d_fuzz_test.sh $<TARGET_FILE:fcstudy>)
# N-contact fuzz campaigns end to end: fuzz --dim n, resume, merge, report.
add_test(NAME cli_n_fuzz COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_n_fuzz_test.sh $<TARGET_FILE:fcstudy>)
# classify and classify3d on large files: all-or-nothing and --keep-going
# hold across the streaming reader's chunks.
add_test(NAME cli_stream COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_stream_test.sh $<TARGET_FILE:fcstudy>)
# Campaigns and the study over two MPI ranks equal one process (as root,
# OpenMPI needs --allow-run-as-root; --oversubscribe lets 2 ranks share fewer cores).
if(FC_MPI)
  add_test(NAME mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.sh $<TARGET_FILE:fcstudy>
           ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)
endif()
# The Debian package (cpack -G DEB) works unpacked: CLI, Python module, find_package.
if(FC_PYTHON)
  set(FC_DEB_TEST_PYTHON ${Python3_EXECUTABLE})
endif()
add_test(NAME deb_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package_test.sh ${CMAKE_SOURCE_DIR}
         ${CMAKE_BINARY_DIR} ${FC_DEB_TEST_PYTHON})
