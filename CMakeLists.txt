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

# The Python module is built for Debian's own python3, never for whichever
# python3 comes first on PATH (a pyenv or conda one has neither Debian's
# pybind11 nor its NumPy). On by default when that python3's headers and
# pybind11 are found.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The python3 the fcstudy module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(FC_PYTHON_FOUND ON)
else()
  set(FC_PYTHON_FOUND OFF)
endif()
option(FC_PYTHON "Build the Python module fcstudy (pybind11, NumPy)" ${FC_PYTHON_FOUND})

find_package(CGAL REQUIRED)
find_package(Qhull REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp gmpxx)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
find_package(OpenMP REQUIRED)  # the study runs its triples on every core
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 CONFIG REQUIRED)          # the command line's option parser
find_package(nlohmann_json CONFIG REQUIRED)  # every JSON file the tool writes
# GLPK ships no CMake or pkg-config file on Debian: find it by hand.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)

if(NOT FC_DEFAULT_PRECISION MATCHES "^(double|interval|exact|filtered)$")
  message(FATAL_ERROR "FC_DEFAULT_PRECISION must be double, interval, exact or filtered, not '${FC_DEFAULT_PRECISION}'")
endif()
string(TOUPPER "${FC_DEFAULT_PRECISION}" FC_DEFAULT_PRECISION_UPPER)
include(GNUInstallDirs)
configure_file(predicates/config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/predicates/config.hpp @ONLY)

# The top-level folders are the layers, and each is a library whose links
# are exactly the edges the architecture allows (README, "Layout"):
#
#   support      neutral helpers: parallel loop, SVG, text formats, CSV,
#                durable files, output directories, triple numbering
#   predicates   number types, precision policies, orientation
#   corpus       -> predicates, support
#   kernels      -> corpus, predicates
#   fuzz         -> kernels, support
#   reports      -> kernels, support
#   cli          -> fuzz, reports (the executable)
#
# A layer sees only the headers of the layers it links: each gets an include
# root of its own (build/layers/<name>/) holding one link, <name> -> the
# source folder, and a sideways or upward include (fuzz/ including reports/,
# say) fails to compile. The test `layers_enforced` checks that it does.
include(cmake/FcLayers.cmake)
fc_layer(support DEPS OpenMP::OpenMP_CXX)
fc_layer(predicates DEPS CGAL::CGAL PkgConfig::GMP PkgConfig::MPFR Eigen3::Eigen)
target_include_directories(fc_predicates PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
fc_layer(corpus DEPS fc_predicates fc_support)
# The built-in 3D objects (corpus/3d/builtin_objects3.cpp): six meshes of
# CGAL's example data, which Debian ships in libcgal-demo. Only those six are
# extracted, at configure time, into the build tree (never the source tree);
# nothing is downloaded. Without the package the build still works and
# `fcstudy corpus3d` says which package to install.
set(FC_BUILTIN_MESHES elephant.off fandisk.off hand.off knot.off pinion.off femur.off)
set(FC_CGAL_DATA_ARCHIVE /usr/share/doc/libcgal-dev/data.tar.gz CACHE FILEPATH
    "CGAL's example data (Debian package libcgal-demo), source of the built-in 3D meshes")
set(FC_MESH_BUILD_DIR ${PROJECT_BINARY_DIR}/data/meshes)
set(FC_MESH_INSTALL_DIR ${CMAKE_INSTALL_FULL_DATADIR}/fcstudy/meshes)
set(fc_mesh_patterns "")
set(fc_mesh_files "")
set(fc_meshes_missing FALSE)
foreach(m IN LISTS FC_BUILTIN_MESHES)
  list(APPEND fc_mesh_patterns data/meshes/${m})
  list(APPEND fc_mesh_files ${FC_MESH_BUILD_DIR}/${m})
  if(NOT EXISTS ${FC_MESH_BUILD_DIR}/${m})
    set(fc_meshes_missing TRUE)
  endif()
endforeach()
if(fc_meshes_missing AND EXISTS ${FC_CGAL_DATA_ARCHIVE})
  file(ARCHIVE_EXTRACT INPUT ${FC_CGAL_DATA_ARCHIVE} DESTINATION ${PROJECT_BINARY_DIR} PATTERNS ${fc_mesh_patterns})
elseif(fc_meshes_missing)
  message(WARNING "${FC_CGAL_DATA_ARCHIVE} not found: the built-in 3D objects need Debian's libcgal-demo package "
          "(scripts/install-deps.sh installs it; then re-run cmake)")
endif()
set_property(SOURCE ${PROJECT_SOURCE_DIR}/corpus/3d/builtin_objects3.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             FC_MESH_BUILD_DIR="${FC_MESH_BUILD_DIR}" FC_MESH_INSTALL_DIR="${FC_MESH_INSTALL_DIR}")
install(FILES ${fc_mesh_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/fcstudy/meshes OPTIONAL)
fc_layer(kernels DEPS fc_corpus fc_predicates Qhull::qhull_r PkgConfig::CCD ${GLPK_LIBRARY})
target_include_directories(fc_kernels PRIVATE ${GLPK_INCLUDE_DIR})
# nlohmann-json is header-only and used by the writers' .cpp files (through
# support/json_text.hpp, which no other header includes) and by the tests
# that parse their output: a build-tree link only, so a project using the
# installed library does not need it.
fc_layer(fuzz DEPS fc_kernels fc_support $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> EXCLUDE harnesses)
fc_layer(reports DEPS fc_kernels fc_support $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# `fc`: the whole library, as another project links it (fcstudy::fc).
add_library(fc INTERFACE)
add_library(fcstudy::fc ALIAS fc)
target_link_libraries(fc INTERFACE fc_reports fc_fuzz fc_kernels fc_corpus fc_predicates fc_support)
target_include_directories(fc INTERFACE
  # Users write #include <fcstudy/kernels/force_closure.hpp>; the headers
  # include each other as "kernels/...", hence both directories.
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fcstudy>)

file(GLOB FC_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(fcstudy ${FC_CLI_SOURCES})
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/layers/cli)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/cli ${PROJECT_BINARY_DIR}/layers/cli/cli SYMBOLIC)
target_include_directories(fcstudy PRIVATE ${PROJECT_BINARY_DIR}/layers/cli)
target_link_libraries(fcstudy PRIVATE fc CLI11::CLI11 nlohmann_json::nlohmann_json)
# MPI: `mpirun -n P fcstudy fuzz|reproduce` spreads one campaign or study over
# the ranks (cli/mpi_world.*, the only MPI code). On by default when found.
find_package(MPI COMPONENTS CXX QUIET)
option(FC_MPI "Run fuzz campaigns and the study over MPI ranks" ${MPI_CXX_FOUND})
if(FC_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "FC_MPI=ON needs MPI for C++ (Debian: libopenmpi-dev openmpi-bin)")
  endif()
  target_link_libraries(fcstudy PRIVATE MPI::MPI_CXX)
  target_compile_definitions(fcstudy PRIVATE FC_MPI=1)
endif()

install(TARGETS fc ${FC_LAYER_TARGETS} EXPORT fcstudyTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS fcstudy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY support predicates corpus kernels fuzz reports DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fcstudy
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

# `cpack -G DEB` (run in the build directory): one Debian package with the
# CLI, the static libraries, the headers, the CMake config and the Python
# module, installed under /usr. The shared libraries the binaries load are
# found by dpkg-shlibdeps; what a project building against the headers needs
# (find_package(fcstudy) finds these) and the module's NumPy are listed.
set(CPACK_PACKAGE_NAME fcstudy)
set(CPACK_PACKAGE_VENDOR "fcstudy")
set(CPACK_PACKAGE_CONTACT "fcstudy maintainers <fcstudy@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "exact-arithmetic robustness studies of grasp force-closure tests")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(FC_DEB_DEPENDS "libcgal-dev, libgmp-dev, libmpfr-dev, libboost-dev, libeigen3-dev, libqhull-dev, libccd-dev, libglpk-dev, pkg-config")
if(FC_PYTHON)
  # The module is built for one Python ABI (3.11 on Debian 12).
  math(EXPR FC_PYTHON_NEXT_MINOR "${Python3_VERSION_MINOR} + 1")
  set(FC_DEB_DEPENDS "${FC_DEB_DEPENDS}, python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${FC_PYTHON_NEXT_MINOR}), python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${FC_DEB_DEPENDS}")
include(CPack)

if(FC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FC_PYTHON)
  if(NOT FC_PYTHON_FOUND)
    message(FATAL_ERROR "FC_PYTHON=ON needs Python 3's headers and pybind11 (Debian: python3-dev pybind11-dev "
            "python3-numpy); found Python3 ${Python3_FOUND} (${Python3_EXECUTABLE}), pybind11 ${pybind11_FOUND}")
  endif()
  # Where Debian's python3 looks, under /usr (the package) and /usr/local (cmake --install).
  set(FC_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
      CACHE STRING "Install directory of the Python module, relative to the prefix")
  add_subdirectory(python)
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
