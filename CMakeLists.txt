cmake_minimum_required(VERSION 3.20)
project(fcstudy VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the benchmarks and the study are meaningless in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

set(FC_DEFAULT_PRECISION "filtered" CACHE STRING
    "Precision policy of fc::force_closure(grasp): double, interval, exact, filtered")
set_property(CACHE FC_DEFAULT_PRECISION PROPERTY STRINGS double interval exact filtered)
option(FC_BUILD_TESTS "Build the Catch2 test suite" ON)
option(FC_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)

find_package(CGAL REQUIRED)
find_package(Qhull REQUIRED)
# The 3D kernels do their vector algebra with Eigen over the build's number type.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp gmpxx)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
find_package(OpenMP REQUIRED)  # the study runs its triples on every core
# GLPK ships no CMake or pkg-config file on Debian: find it by hand.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)

if(NOT FC_DEFAULT_PRECISION MATCHES "^(double|interval|exact|filtered)$")
  message(FATAL_ERROR "FC_DEFAULT_PRECISION must be double, interval, exact or filtered, not '${FC_DEFAULT_PRECISION}'")
endif()
string(TOUPPER "${FC_DEFAULT_PRECISION}" FC_DEFAULT_PRECISION_UPPER)
include(GNUInstallDirs)
configure_file(predicates/config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/predicates/config.hpp @ONLY)

# Every .cpp of the library's folders belongs to the library (one concept a
# file, so files come and go with the concepts); CONFIGURE_DEPENDS re-globs.
file(GLOB FC_LIBRARY_SOURCES CONFIGURE_DEPENDS
  predicates/*.cpp corpus/*.cpp kernels/*.cpp kernels/*/*.cpp fuzz/*.cpp reports/*.cpp)
add_library(fc STATIC ${FC_LIBRARY_SOURCES})
add_library(fcstudy::fc ALIAS fc)
target_include_directories(fc PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  # Users write #include <fcstudy/kernels/force_closure.hpp>; the headers
  # include each other as "kernels/...", hence both directories.
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fcstudy>)
target_include_directories(fc PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(fc PUBLIC CGAL::CGAL Eigen3::Eigen PkgConfig::GMP PkgConfig::MPFR Qhull::qhull_r PkgConfig::CCD
                      ${GLPK_LIBRARY} OpenMP::OpenMP_CXX)
# Results must not depend on the compiler's FMA choices; CGAL's intervals need
# GCC to respect the rounding mode they set.
target_compile_options(fc PUBLIC -ffp-contract=off
  $<$<CXX_COMPILER_ID:GNU>:-frounding-math>)

file(GLOB FC_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(fcstudy ${FC_CLI_SOURCES})
target_link_libraries(fcstudy PRIVATE fc)

install(TARGETS fc EXPORT fcstudyTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS fcstudy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY predicates kernels corpus reports DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fcstudy
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/predicates/config.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fcstudy/predicates)
install(EXPORT fcstudyTargets NAMESPACE fcstudy:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fcstudy)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/fcstudyConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/fcstudyConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fcstudy)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fcstudyConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fcstudyConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/fcstudyConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fcstudy)

if(FC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FC_FUZZ)
  # libFuzzer and -fsanitize=fuzzer exist only in LLVM clang (not GCC, not AppleClang).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FC_FUZZ=ON needs clang (libFuzzer), but the C++ compiler is "
            "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Configure a separate build directory with "
            "-DCMAKE_CXX_COMPILER=clang++-14, or let scripts/run-fuzzers.sh do it.")
  endif()
  add_subdirectory(fuzz/harnesses)
endif()
