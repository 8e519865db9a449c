# sb_algorithms: the methods themselves. No VTK, no Qt (ARCHITECTURE.md, Layers).
sb_library(sb_algorithms
  SOURCES
    core/error.cpp
    core/tri_mesh.cpp
    core/camera.cpp
    core/sketch.cpp
    core/project.cpp
    core/file_util.cpp
    core/mesh_validation.cpp
    core/mesh_topology.cpp
    contours/occluding_contours.cpp
    contours/zero_set.cpp
    contours/curvature.cpp
    contours/suggestive_contours.cpp
    correspondence/contour_correspondence.cpp
    correspondence/guided_contour.cpp
    correspondence/hmm_correspondence.cpp
    deformation/laplacian_editing.cpp
    deformation/linear_blend_skinning.cpp
    skeleton/skeleton.cpp
    skeleton/sketch_skeleton.cpp
    deformation/mean_value_encoding.cpp
    deformation/arap.cpp
    deformation/template_deformation.cpp
    core/session.cpp
  PUBLIC
    Eigen3::Eigen
    nlohmann_json::nlohmann_json
    ${OpenCV_LIBS}
  PRIVATE
    PkgConfig::FLANN
    CGAL::CGAL CGAL::Eigen3_support)
target_include_directories(sb_algorithms SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
