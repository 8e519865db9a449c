# sb_evaluation: metrics, experiments, charts and the report. VTK yes, Qt no.
sb_library(sb_evaluation
  SOURCES
    results_table.cpp
    reference_results.cpp
    benchmark.cpp
    charts.cpp
    mesh_quality.cpp
    report.cpp
    sections/environment.cpp
    sections/mesh_io.cpp
    sections/deformation.cpp
    sections/boxes.cpp
    sections/gallery.cpp
    sections/sfs.cpp
    sections/reliability.cpp
    sections/retrieval.cpp
    sections/modelling.cpp
    deformation_metrics.cpp
    deformation_gallery.cpp
    deformation_comparison.cpp
    line_figures.cpp
    scenario.cpp
    crash_safety.cpp
    retrieval_metrics.cpp
    distance_cache.cpp
    sketch_queries.cpp
    modelling_metrics.cpp
  PUBLIC
    sb_datasets
    VTK::ChartsCore VTK::CommonColor VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2
    VTK::IOImage VTK::RenderingFreeType)
vtk_module_autoinit(TARGETS sb_evaluation MODULES ${SB_VTK_AUTOINIT_MODULES})

# Versions for the environment section (strings only: no Qt/PCL headers here).
file(STRINGS "${SB_PCL_INCLUDE_DIR}/pcl/pcl_config.h" _pcl_ver REGEX "#define PCL_VERSION_PRETTY")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" _pcl_ver "${_pcl_ver}")
target_compile_definitions(sb_evaluation PRIVATE
  SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SB_BINARY_DIR="${CMAKE_BINARY_DIR}"
  SB_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  SB_QT_VERSION="${Qt6_VERSION}"
  SB_PCL_VERSION="${_pcl_ver}"
  SB_CGAL_VERSION="${CGAL_VERSION}"
  SB_CERES_VERSION="${Ceres_VERSION}"
  SB_FLANN_VERSION="${FLANN_VERSION}")
