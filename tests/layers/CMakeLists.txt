# Probes of the layer rule (CMakeLists.txt at the top): each is an object
# library with the include path of the fuzz layer, built only by the test.
add_library(fc_layers_probe_allowed OBJECT EXCLUDE_FROM_ALL fuzz_sees_kernels.cpp)
target_link_libraries(fc_layers_probe_allowed PRIVATE fc_fuzz)
add_library(fc_layers_probe_sideways OBJECT EXCLUDE_FROM_ALL fuzz_sees_reports.cpp)
target_link_libraries(fc_layers_probe_sideways PRIVATE fc_fuzz)
add_test(NAME layers_enforced
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${CMAKE_BINARY_DIR})
