# fc_layer(NAME DEPS targets... [EXCLUDE subfolders...])
#
# Makes the static library fc_NAME of every .cpp in NAME/ and its direct
# subfolders (one concept a file, so files come and go with the concepts;
# CONFIGURE_DEPENDS re-globs), linked PUBLIC to DEPS. Its include root is
# build/layers/NAME/, which holds only the link NAME -> the source folder, so
# code that links fc_NAME sees NAME/ and what NAME's own links bring, and
# nothing else. The flags every layer shares are set here too.
set(FC_LAYER_TARGETS "")
function(fc_layer name)
  cmake_parse_arguments(L "" "" "DEPS;EXCLUDE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${name}/*.cpp ${PROJECT_SOURCE_DIR}/${name}/*/*.cpp)
  foreach(sub IN LISTS L_EXCLUDE)
    foreach(f IN LISTS sources)
      string(FIND "${f}" "${PROJECT_SOURCE_DIR}/${name}/${sub}/" at)
      if(at EQUAL 0)
        list(REMOVE_ITEM sources "${f}")
      endif()
    endforeach()
  endforeach()
  set(root ${PROJECT_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${name} ${root}/${name} SYMBOLIC)
  if(sources)
    add_library(fc_${name} STATIC ${sources})
    set(scope PUBLIC)
  else()
    add_library(fc_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(fc_${name} ${scope} $<BUILD_INTERFACE:${root}>)
  target_link_libraries(fc_${name} ${scope} ${L_DEPS})
  # Results must not depend on the compiler's FMA choices; CGAL's intervals
  # need GCC to respect the rounding mode they set.
  target_compile_options(fc_${name} ${scope} -ffp-contract=off $<$<CXX_COMPILER_ID:GNU>:-frounding-math>)
  set(FC_LAYER_TARGETS ${FC_LAYER_TARGETS} fc_${name} PARENT_SCOPE)
endfunction()
