# sb_project: the project file and its pipeline graph, the workbench's one
# model format (ARCHITECTURE.md, Data types). No VTK, no Qt.
sb_library(sb_project
  SOURCES
    project.cpp
    project_boxes.cpp
    pipeline_graph.cpp
  PUBLIC
    sb_algorithms)
