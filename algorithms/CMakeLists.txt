# sb_algorithms: the methods themselves. No VTK, no Qt (ARCHITECTURE.md, Layers).
sb_library(sb_algorithms
  SOURCES
    core/error.cpp
    core/tri_mesh.cpp
    core/camera.cpp
    core/sketch.cpp
    core/file_util.cpp
    core/mesh_validation.cpp
    core/mesh_topology.cpp
    core/surface_locator.cpp
    core/bspline.cpp
    core/param_schema.cpp
    contours/occluding_contours.cpp
    contours/zero_set.cpp
    contours/silhouette.cpp
    contours/curvature.cpp
    contours/suggestive_contours.cpp
    correspondence/contour_correspondence.cpp
    correspondence/guided_contour.cpp
    correspondence/hmm_correspondence.cpp
    deformation/laplacian_editing.cpp
    deformation/linear_blend_skinning.cpp
    skeleton/skeleton.cpp
    skeleton/sketch_skeleton.cpp
    skeleton/skin_weights.cpp
    skeleton/curve_skeleton.cpp
    skeleton/joint_pairing.cpp
    skeleton/limb_pairing.cpp
    deformation/mean_value_encoding.cpp
    deformation/arap.cpp
    deformation/template_deformation.cpp
    deformation/model_from_sketch.cpp
    deformation/silhouette_warp.cpp
    deformation/fold_relaxation.cpp
    correspondence/outline_matching.cpp
    core/session.cpp
    boxes/box_inference.cpp
    boxes/box_fit.cpp
    boxes/box_strokes.cpp
    boxes/box_io.cpp
    deformation/cage_deformation.cpp
    boxes/line_of_action.cpp
    boxes/small_dense_solve.cpp
    boxes/sculpt.cpp
    boxes/sculpt_shape.cpp
    boxes/box_parts.cpp
    sfs/shape_from_shading.cpp
    sfs/height_from_shading.cpp
    primitives/primitives.cpp
    primitives/primitive_editing.cpp
    detail/exponential_map.cpp
    detail/detail_transfer.cpp
    descriptors/shape2d.cpp
    descriptors/shape3d.cpp
    descriptors/galif.cpp
    descriptors/pcl_descriptors.cpp
    descriptors/esf_seeded.cpp
    descriptors/shape_context.cpp
    descriptors/css.cpp
    descriptors/sift_bof.cpp
    retrieval/line_drawing.cpp
    retrieval/sketch_index.cpp
    retrieval/region_layout.cpp
    retrieval/upright_frame.cpp
    retrieval/reranking.cpp
    retrieval/parallel_chunks.cpp
  PUBLIC
    Eigen3::Eigen
    nlohmann_json::nlohmann_json
    ${OpenCV_LIBS}
  PRIVATE
    PkgConfig::FLANN
    CGAL::CGAL CGAL::Eigen3_support
    Ceres::ceres
    sb::pcl_features sb::pcl_search sb::pcl_kdtree sb::pcl_common)
target_include_directories(sb_algorithms SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

# CHOLMOD (SuiteSparse) for the deformation solvers when present (PLATFORM.md:
# optional, faster); Eigen's SimplicialLDLT otherwise.
find_library(SB_CHOLMOD_LIBRARY cholmod)
find_path(SB_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
if(SB_CHOLMOD_LIBRARY AND SB_CHOLMOD_INCLUDE_DIR)
  # Private: only the solvers' .cpp files include sparse_spd_solver.h.
  target_compile_definitions(sb_algorithms PRIVATE SB_HAVE_CHOLMOD)
  target_include_directories(sb_algorithms SYSTEM PRIVATE ${SB_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(sb_algorithms PRIVATE ${SB_CHOLMOD_LIBRARY})
endif()
