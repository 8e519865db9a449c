# Every third-party dependency, found once, as imported targets.
# The order and the workarounds follow ../shared/docs/PLATFORM.md.

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

# --- Eigen, nlohmann-json, CLI11, spdlog/fmt ---------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)

# --- OpenCV (core, imgproc, imgcodecs, features2d for SIFT; contrib ximgproc for thinning)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d ximgproc)

# --- giflib: OpenCV 4.6 cannot read GIF (PLATFORM.md, Packages) --------------
find_package(GIF REQUIRED)

# --- FLANN: no CMake config in Debian (trap 4) -------------------------------
pkg_check_modules(FLANN REQUIRED IMPORTED_TARGET flann)

# --- PCL without find_package(PCL) (trap 3) -----------------------------------
# PCLConfig re-finds VTK with the Qt 5 module; we make imported targets of the
# few VTK-free PCL libraries instead.
find_package(Boost REQUIRED)
find_path(SB_PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 REQUIRED)
foreach(comp common features kdtree search filters sample_consensus octree registration)
  find_library(SB_PCL_${comp}_LIBRARY NAMES pcl_${comp} REQUIRED)
  add_library(sb::pcl_${comp} UNKNOWN IMPORTED)
  set_target_properties(sb::pcl_${comp} PROPERTIES
    IMPORTED_LOCATION "${SB_PCL_${comp}_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SB_PCL_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "Boost::headers;Eigen3::Eigen;PkgConfig::FLANN")
endforeach()

# --- CGAL (header-only in 5.5) and Ceres -------------------------------------
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
include(CGAL_Eigen3_support) # CGAL::Eigen3_support (defines CGAL_EIGEN3_ENABLED)
find_package(Ceres 2.1 REQUIRED)

# --- Python (the sketchbench package, workbench/python) ---------------------
# Before VTK: VTK::Python's link interface names Python3::Module, which must
# exist in the scope VTK's targets are imported into. Debian's interpreter,
# not one first on PATH (pyenv, venvs): python3-vtk9 is built for it.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)

# --- VTK: MPI first (trap 2), explicit module targets only (trap 1) -----------
find_package(MPI REQUIRED COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonTransforms CommonColor
  FiltersCore FiltersGeneral FiltersSources FiltersHybrid FiltersModeling FiltersExtraction
  IOGeometry IOPLY IOXML IOImage IOExport IOLegacy
  ImagingCore
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  RenderingContext2D RenderingContextOpenGL2
  InteractionStyle InteractionWidgets
  ChartsCore ViewsContext2D)

# VTK modules that need factory registration (trap 6).
set(SB_VTK_AUTOINIT_MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
    VTK::RenderingFreeType VTK::RenderingContextOpenGL2)

# --- Qt 6 (the GUI only) -----------------------------------------------------
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test)

# --- GoogleTest --------------------------------------------------------------
find_package(GTest REQUIRED)
