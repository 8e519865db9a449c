# Tests: GoogleTest units mirroring the source tree, CLI end-to-end tests,
# a Qt GUI test under Xvfb, and the Qt 5 link guard (PLATFORM.md, trap 5).
include(GoogleTest)

set(SB_TEST_ENV "SKETCHBENCH_STATE_DIR=${CMAKE_BINARY_DIR}/test-state")
# Cached distance matrices and generated template sets go to the build tree, never the source's datasets/cache.
set(SB_TEST_CACHE "SKETCHBENCH_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache")

add_executable(sb_unit_tests
  algorithms/test_core.cpp
  project/test_project.cpp
  algorithms/test_param_schema.cpp
  algorithms/test_mesh_validation.cpp
  algorithms/test_contours.cpp
  algorithms/test_deformation.cpp
  algorithms/test_deformation_weights.cpp
  algorithms/test_correspondence.cpp
  algorithms/test_skeleton.cpp
  algorithms/test_modelling.cpp
  algorithms/test_fold_relaxation.cpp
  algorithms/test_silhouette_warp.cpp
  algorithms/test_skin_weights.cpp
  algorithms/test_boxes.cpp
  algorithms/test_box_strokes.cpp
  algorithms/test_cage.cpp
  algorithms/test_line_of_action.cpp
  algorithms/test_sculpt.cpp
  algorithms/test_box_parts.cpp
  algorithms/test_sfs.cpp
  algorithms/test_detail.cpp
  algorithms/test_primitive_editing.cpp
  algorithms/test_descriptors.cpp
  algorithms/test_descriptors_extra.cpp
  algorithms/test_inner_distance.cpp
  algorithms/test_retrieval.cpp
  algorithms/test_primitives.cpp
  filters/test_box_filter.cpp
  filters/test_mesh_io.cpp
  filters/test_conversions.cpp
  filters/test_image_io.cpp
  filters/test_property_table.cpp
  filters/test_filter_registry.cpp
  filters/test_data_io.cpp
  filters/test_pipeline_graph.cpp
  filters/test_model_filter.cpp
  filters/test_rendering.cpp
  filters/test_deformation_filters.cpp
  filters/test_hybrid_filters.cpp
  evaluation/test_results.cpp
  evaluation/test_crash_safety.cpp
  evaluation/test_retrieval_metrics.cpp
  evaluation/test_sketch_queries.cpp
  evaluation/test_scenario.cpp
  evaluation/test_deformation_metrics.cpp
  evaluation/test_deformation_comparison.cpp
  evaluation/test_modelling_metrics.cpp
  evaluation/test_line_figures.cpp
  reliability/test_bad_input.cpp
  datasets/test_makehuman.cpp
  datasets/test_muscles.cpp
  datasets/test_synthetic_session.cpp)
target_link_libraries(sb_unit_tests PRIVATE sb_evaluation GIF::GIF GTest::gtest_main)
target_compile_definitions(sb_unit_tests PRIVATE SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sb_warnings(sb_unit_tests)
vtk_module_autoinit(TARGETS sb_unit_tests MODULES ${SB_VTK_AUTOINIT_MODULES})
gtest_discover_tests(sb_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${SB_TEST_ENV};${SB_TEST_CACHE}")

# One file per subcommand (workbench/cli/commands/NAME.cpp -> cli/test_NAME.cpp).
add_executable(sb_cli_tests
  cli/test_main.cpp cli/test_info.cpp cli/test_convert.cpp cli/test_render.cpp cli/test_contours.cpp
  cli/test_session.cpp cli/test_deform.cpp cli/test_skeleton.cpp cli/test_templates.cpp cli/test_sfs.cpp
  cli/test_detail.cpp cli/test_primitives.cpp cli/test_report.cpp cli/test_boxes.cpp cli/test_bench.cpp
  cli/test_retrieval.cpp cli/test_model.cpp cli/test_filters.cpp cli/test_filter.cpp)
target_link_libraries(sb_cli_tests PRIVATE sb_datasets GTest::gtest_main)
target_compile_definitions(sb_cli_tests PRIVATE
  SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SB_CLI="$<TARGET_FILE:sketchbench>")
add_dependencies(sb_cli_tests sketchbench)
sb_warnings(sb_cli_tests)
gtest_discover_tests(sb_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${SB_TEST_ENV};${SB_TEST_CACHE}")

set(CMAKE_AUTOMOC ON)
add_executable(sb_gui_tests gui/test_gui.cpp)
target_link_libraries(sb_gui_tests PRIVATE sb_app Qt6::Test)
target_compile_definitions(sb_gui_tests PRIVATE SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SB_BINARY_DIR="${CMAKE_BINARY_DIR}")
sb_warnings(sb_gui_tests)
vtk_module_autoinit(TARGETS sb_gui_tests MODULES ${SB_VTK_AUTOINIT_MODULES})
# One ctest entry per test function (each a fresh process and window), run
# one at a time: they share the X display, and screen grabs and keyboard
# focus must not see another test's window.
file(STRINGS gui/test_gui.cpp SB_GUI_SLOTS REGEX "^  void [A-Za-z0-9_]+\\(\\) {")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/test_gui.cpp)
foreach(line ${SB_GUI_SLOTS})
  string(REGEX REPLACE "^  void ([A-Za-z0-9_]+)\\(\\) {.*" "\\1" slot "${line}")
  if(slot MATCHES "^(init|cleanup|initTestCase|cleanupTestCase)$")
    continue()
  endif()
  add_test(NAME gui.workbench.${slot} COMMAND sb_gui_tests ${slot})
  set_tests_properties(gui.workbench.${slot} PROPERTIES
    ENVIRONMENT "${SB_TEST_ENV}_gui_${slot};${SB_TEST_CACHE}" TIMEOUT 300 RESOURCE_LOCK gui_display)
endforeach()

# The controllers' GUI tests (workbench/app/*_controller.h), one ctest
# entry per test function like the workbench tests.
foreach(suite pipeline retrieval template boxes hybrid)
  set(exe sb_${suite}_gui_tests)
  add_executable(${exe} gui/test_${suite}_controller.cpp)
  target_link_libraries(${exe} PRIVATE sb_app Qt6::Test)
  target_compile_definitions(${exe} PRIVATE SB_BINARY_DIR="${CMAKE_BINARY_DIR}")
  sb_warnings(${exe})
  vtk_module_autoinit(TARGETS ${exe} MODULES ${SB_VTK_AUTOINIT_MODULES})
  file(STRINGS gui/test_${suite}_controller.cpp slots REGEX "^  void [A-Za-z0-9_]+\\(\\) {")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/test_${suite}_controller.cpp)
  foreach(line ${slots})
    string(REGEX REPLACE "^  void ([A-Za-z0-9_]+)\\(\\) {.*" "\\1" slot "${line}")
    if(slot MATCHES "^(init|cleanup|initTestCase|cleanupTestCase)$")
      continue()
    endif()
    add_test(NAME gui.${suite}.${slot} COMMAND ${exe} ${slot})
    set_tests_properties(gui.${suite}.${slot} PROPERTIES
      ENVIRONMENT "${SB_TEST_ENV}_${suite}_${slot};${SB_TEST_CACHE}" TIMEOUT 300 RESOURCE_LOCK gui_display)
  endforeach()
endforeach()

# The workspaces at screen level, each size on its own Xvfb screen (xvfb-run
# gives the test its own display; the lock keeps two xvfb-run -a from racing
# for one display number).
add_executable(sb_workspace_tests gui/test_workspaces.cpp)
target_link_libraries(sb_workspace_tests PRIVATE sb_app Qt6::Test)
target_compile_definitions(sb_workspace_tests PRIVATE SB_BINARY_DIR="${CMAKE_BINARY_DIR}")
sb_warnings(sb_workspace_tests)
vtk_module_autoinit(TARGETS sb_workspace_tests MODULES ${SB_VTK_AUTOINIT_MODULES})
foreach(screen 1366x768 1920x1080)
  add_test(NAME gui.workspaces_${screen}
    COMMAND xvfb-run -a -s "-screen 0 ${screen}x24" $<TARGET_FILE:sb_workspace_tests>)
  set_tests_properties(gui.workspaces_${screen} PROPERTIES
    ENVIRONMENT "${SB_TEST_ENV}_workspaces_${screen};${SB_TEST_CACHE}" TIMEOUT 300 RESOURCE_LOCK xvfb_run)
endforeach()

# Debian's VTK Qt module is Qt 5: the GUI binary must link Qt 6 and never Qt 5.
add_test(NAME build.no_qt5_linked
  COMMAND sh -c "out=$(ldd \"$1\") || exit 2; echo \"$out\" | grep -q libQt6Widgets || { echo 'Qt 6 not linked'; exit 1; }; if echo \"$out\" | grep libQt5; then echo 'Qt 5 is linked'; exit 1; fi" sh $<TARGET_FILE:sketchbench>)

# Security basics: no process started with user-supplied strings.
add_test(NAME reliability.no_shell_outs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reliability/no_shell_outs.sh ${PROJECT_SOURCE_DIR})

# Fuzz targets: corpus and crash-regression replays (and libFuzzer executables with SB_FUZZ=ON).
add_subdirectory(fuzz)

# ./run test --sanitize preloads this (tests/sanitizers/keep_libraries_loaded.c):
# a dlclose that keeps libraries loaded, so LeakSanitizer can name them. Built
# without instrumentation: it is loaded before the sanitizer runtime.
if(SB_FUZZ OR SB_SANITIZE)
  add_library(sb_keep_libraries_loaded SHARED sanitizers/keep_libraries_loaded.c)
  target_compile_options(sb_keep_libraries_loaded PRIVATE -fno-sanitize=all)
  set_target_properties(sb_keep_libraries_loaded PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
endif()

# CI's sanitizer subset (docs/reliability.md): the full ./run test --sanitize
# needs an hour-long instrumented build, too long for CI; this compiles
# algorithms/core and the project file (projects, sketches, sessions, atomic
# file writes, meshes and their validation) once more with ASan + UBSan inside the normal build, with
# its unit tests, in about a minute, and ctest runs it as sanitize.core.
if(NOT SB_FUZZ AND NOT SB_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  file(GLOB SB_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/algorithms/core/*.cpp)
  add_executable(sb_core_sanitized ${SB_CORE_SOURCES} ${PROJECT_SOURCE_DIR}/workbench/project/project.cpp
                 ${PROJECT_SOURCE_DIR}/workbench/project/pipeline_graph.cpp
                 algorithms/test_core.cpp project/test_project.cpp algorithms/test_mesh_validation.cpp)
  set_target_properties(sb_core_sanitized PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
  target_include_directories(sb_core_sanitized PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(sb_core_sanitized PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json CGAL::CGAL GTest::gtest_main)
  target_compile_options(sb_core_sanitized PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(sb_core_sanitized PRIVATE -fsanitize=address,undefined)
  sb_warnings(sb_core_sanitized)
  add_test(NAME sanitize.core COMMAND sb_core_sanitized)
  set_tests_properties(sanitize.core PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;${SB_TEST_ENV}")
endif()

# Python (docs/python.md): each tests/python/test_NAME.py is one ctest,
# python.NAME, run by Debian's python3 with pytest against the package
# assembled in build/python (workbench/python). No bytecode is written into
# the source tree.
if(TARGET _sketchbench)
  file(GLOB SB_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${SB_PYTHON_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" test_name ${test_name})
    add_test(NAME python.${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(python.${test_name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${SB_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;SB_SOURCE_DIR=${PROJECT_SOURCE_DIR};SB_CLI=$<TARGET_FILE:sketchbench>;${SB_TEST_ENV};${SB_TEST_CACHE}")
  endforeach()
endif()
