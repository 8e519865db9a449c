# The sketchbench command (and `sketchbench gui`, the workbench): main.cpp
# registers the subcommands of commands/, one file each.
add_executable(sketchbench
  main.cpp
  allocator_policy.cpp
  commands/registry.cpp
  commands/common.cpp
  commands/gui.cpp
  commands/info.cpp
  commands/convert.cpp
  commands/render.cpp
  commands/contours.cpp
  commands/session.cpp
  commands/deform.cpp
  commands/skeleton.cpp
  commands/templates.cpp
  commands/sfs.cpp
  commands/detail.cpp
  commands/primitives.cpp
  commands/report.cpp
  commands/boxes.cpp
  commands/bench.cpp
  commands/filters.cpp
  commands/filter.cpp
  commands/pipeline.cpp
  commands/retrieval.cpp
  commands/model.cpp
  commands/scenario.cpp)
target_link_libraries(sketchbench PRIVATE sb_app CLI11::CLI11)
sb_warnings(sketchbench)
vtk_module_autoinit(TARGETS sketchbench MODULES ${SB_VTK_AUTOINIT_MODULES})
