# sb_datasets: data set loaders, generators and the project's own small data.
sb_library(sb_datasets
  SOURCES dataset_paths.cpp
  PUBLIC sb_vtk)
target_compile_definitions(sb_datasets PRIVATE SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
