# sb_datasets: data set loaders, generators and the project's own small data.
sb_library(sb_datasets
  SOURCES dataset_paths.cpp synthetic_session.cpp template_meshes.cpp makehuman.cpp muscles.cpp shape_sets.cpp model_collection.cpp sketch_set.cpp rig_cache.cpp box_drawings.cpp scenarios.cpp
  PUBLIC sb_vtk
  PRIVATE VTK::FiltersModeling VTK::FiltersCore VTK::FiltersGeneral)
target_compile_definitions(sb_datasets PRIVATE SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
