# The sketchbench command (and `sketchbench gui`, the workbench).
add_executable(sketchbench main.cpp retrieval_commands.cpp model_commands.cpp)
target_link_libraries(sketchbench PRIVATE sb_app CLI11::CLI11)
sb_warnings(sketchbench)
vtk_module_autoinit(TARGETS sketchbench MODULES ${SB_VTK_AUTOINIT_MODULES})
