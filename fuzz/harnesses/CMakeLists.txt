# The libFuzzer harnesses (FC_FUZZ=ON, clang only; README.md here says how to
# run them). They need only the reader, the exact number text and the kernels'
# headers, so they get their own small sanitized library of those three
# sources rather than `fc`, which would drag Qhull, GLPK, CGAL's exact hull
# and OpenMP into every sanitized build.

# Everything the fuzzer reaches is built with ASan and UBSan, and UBSan must
# abort (not print and go on) so that libFuzzer sees undefined behaviour as a
# crash and saves the input.
set(FC_FUZZ_SANITIZERS address,undefined)
set(FC_FUZZ_COMMON_OPTIONS
  -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer
  # Results must not depend on the compiler's FMA choices (as for `fc`).
  -ffp-contract=off
  # Assertions on, whatever the build type: CGAL's own checks (intervals
  # constructed the wrong way round, its run-time rounding-mode test) are
  # part of what a fuzz build should catch.
  -UNDEBUG)

add_library(fc_fuzz_support STATIC
  ${PROJECT_SOURCE_DIR}/corpus/grasps_io.cpp
  ${PROJECT_SOURCE_DIR}/corpus/line_reader.cpp
  ${PROJECT_SOURCE_DIR}/corpus/n/n_grasp_line.cpp
  ${PROJECT_SOURCE_DIR}/corpus/rational_text.cpp
  ${PROJECT_SOURCE_DIR}/predicates/nearest_double.cpp)
target_include_directories(fc_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_fuzz_support PUBLIC CGAL::CGAL PkgConfig::GMP PkgConfig::MPFR)
target_compile_options(fc_fuzz_support
  PUBLIC ${FC_FUZZ_COMMON_OPTIONS}
  # Coverage instrumentation without libFuzzer's main: the harness brings it.
  PRIVATE -fsanitize=fuzzer-no-link,${FC_FUZZ_SANITIZERS})

# The 3D harness adds the `.grasps3` reader and its exact pointed-cone test;
# the 3D kernels are headers over Eigen (CORE::Expr comes with CGAL).
add_library(fc_fuzz_support3 STATIC
  ${PROJECT_SOURCE_DIR}/corpus/3d/grasps3_io.cpp
  ${PROJECT_SOURCE_DIR}/corpus/3d/pointed_cone.cpp)
target_link_libraries(fc_fuzz_support3 PUBLIC fc_fuzz_support Eigen3::Eigen)
target_compile_options(fc_fuzz_support3 PRIVATE -fsanitize=fuzzer-no-link,${FC_FUZZ_SANITIZERS})

# One executable per harness; its source defines LLVMFuzzerTestOneInput.
function(fc_add_fuzzer name)
  set(support fc_fuzz_support)
  if(ARGC GREATER 1)
    set(support ${ARGV1})
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${support})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${FC_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${FC_FUZZ_SANITIZERS})
endfunction()

fc_add_fuzzer(grasps_reader_fuzzer)
fc_add_fuzzer(verdict_agreement_fuzzer)
fc_add_fuzzer(verdict3_agreement_fuzzer fc_fuzz_support3)

# Writes the binary seeds of corpus/fuzz_seeds/verdict_agreement/ from the
# grasps listed in its source, in the byte format of grasp_line_from_bytes.hpp.
# Only built when asked for: `cmake --build B --target write_verdict_seeds`.
add_executable(write_verdict_seeds EXCLUDE_FROM_ALL write_verdict_seeds.cpp)
target_link_libraries(write_verdict_seeds PRIVATE fc_fuzz_support)
target_compile_options(write_verdict_seeds PRIVATE -fsanitize=${FC_FUZZ_SANITIZERS})
target_link_options(write_verdict_seeds PRIVATE -fsanitize=fuzzer-no-link,${FC_FUZZ_SANITIZERS})
