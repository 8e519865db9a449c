# Fuzzing (docs/reliability.md). The targets (fuzz_targets.cpp)
# are a library; the normal build replays each target's seed corpus and crash
# regressions (ctest fuzz.replay.NAME); with SB_FUZZ=ON (clang, ./run fuzz)
# one libFuzzer executable per target is built.
sb_library(sb_fuzz_targets SOURCES fuzz_targets.cpp PUBLIC sb_datasets)

add_executable(sb_fuzz_replay fuzz_replay.cpp)
target_link_libraries(sb_fuzz_replay PRIVATE sb_fuzz_targets)

set(SB_FUZZ_TARGETS mesh_obj mesh_off mesh_ply mesh_stl mesh_vtp sketch session project
    image_png image_gif image_pgm cla mh_target mh_skel mh_weights boxes index)
foreach(t ${SB_FUZZ_TARGETS})
  add_test(NAME fuzz.replay.${t}
           COMMAND sb_fuzz_replay ${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  if(SB_FUZZ)
    add_executable(fuzz_${t} fuzz_entry.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE SB_FUZZ_TARGET="${t}")
    target_link_libraries(fuzz_${t} PRIVATE sb_fuzz_targets)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
