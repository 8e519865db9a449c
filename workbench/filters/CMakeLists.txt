# sb_vtk: algorithms wrapped as VTK filters, conversions, I/O, offscreen
# rendering. VTK yes, Qt no (ARCHITECTURE.md, Layers).
sb_library(sb_vtk
  SOURCES
    vtk_conversions.cpp
    vtk_camera.cpp
    mesh_io.cpp
    data_io.cpp
    vtp_check.cpp
    image_io.cpp
    property_table.cpp
    filter_registry.cpp
    vtkSbMeshClean.cpp
    vtkSbModelFromSketch.cpp
    vtkSbOccludingContours.cpp
    vtkSbBoxInference.cpp
    vtkSbCageDeform.cpp
    vtkSbBoxSculpt.cpp
    vtkSbLineOfAction.cpp
    vtkSbGeneralizedCylinder.cpp
    vtkSbEllipsoid.cpp
    vtkSbBox.cpp
    vtkSbPrimitiveUnion.cpp
    vtkSbShapeFromShading.cpp
    vtkSbReliefMesh.cpp
    vtkSbExponentialMap.cpp
    vtkSbDetailTransfer.cpp
    vtkSbSuggestiveContours.cpp
    vtkSbContourCorrespondence.cpp
    vtkSbSkeletonDeform.cpp
    vtkSbHandleDeform.cpp
    vtkSbLaplacianDeform.cpp
    vtkSbMeanValueDeform.cpp
    vtkSbArapDeform.cpp
    pipeline_util.cpp
    pipeline_runner.cpp
    template_pipeline.cpp
    offscreen_renderer.cpp
  PUBLIC
    sb_project
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
    VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersHybrid
    VTK::IOGeometry VTK::IOPLY VTK::IOXML
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType
    VTK::RenderingContextOpenGL2
  PRIVATE
    GIF::GIF)
vtk_module_autoinit(TARGETS sb_vtk MODULES ${SB_VTK_AUTOINIT_MODULES})
