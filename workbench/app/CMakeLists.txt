# sb_app: the Qt 6 workbench. The only library that links Qt.
set(CMAKE_AUTOMOC ON)
sb_library(sb_app
  SOURCES
    vtk_view_widget.cpp
    chart_view.cpp
    document.cpp
    commands.cpp
    sketch_pane.cpp
    property_panel.cpp
    pipeline_controller.cpp
    status_progress.cpp
    workspaces.cpp
    main_window.cpp
    interaction_mode.cpp
    boxes_controller.cpp
    hybrid_controller.cpp
    template_controller.cpp
    retrieval_controller.cpp
    scenario_player.cpp
    gui_main.cpp
  PUBLIC
    sb_evaluation
    Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
    VTK::InteractionStyle VTK::RenderingOpenGL2 VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS sb_app MODULES ${SB_VTK_AUTOINIT_MODULES})
