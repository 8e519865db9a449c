# Helpers shared by every SketchBench target.

# Project code builds warning-free with -Wall -Wextra; third-party headers are
# included as SYSTEM so their warnings stay out of our build log.
function(sb_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()

# sb_library(NAME SOURCES ... LINK ...): a static library of the project.
function(sb_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  sb_warnings(${name})
endfunction()
