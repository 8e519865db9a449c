#pragma once
// Conversions between VTK data objects and the algorithm types, in one place.
// vtkPolyData <-> TriMesh (points, triangles, normals, point-data scalars) and
// vtkImageData <-> cv::Mat (VTK's origin is bottom-left, images are top-left:
// rows are flipped both ways).
#include <vtkSmartPointer.h>

#include <opencv2/core.hpp>

#include "algorithms/core/mesh_validation.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"

class vtkPolyData;
class vtkImageData;

namespace sb {

// Triangles, vertex normals ("Normals") and every named field as a point-data array.
vtkSmartPointer<vtkPolyData> toPolyData(const TriMesh& mesh);

// Polygons and triangle strips become a soup; lines and vertices are ignored.
PolygonSoup polygonSoupFromPolyData(vtkPolyData* polyData);
// Triangulated; single-component point-data arrays become fields, "Normals" normals.
TriMesh fromPolyData(vtkPolyData* polyData);

// Polylines as VTK lines (closed ones repeat their first point).
vtkSmartPointer<vtkPolyData> polylinesToPolyData(const std::vector<Polyline3>& curves);

// The lines of a polydata (polylines and line cells) as 2D polylines (x, y; z dropped), in cell order.
std::vector<Polyline2> polylines2FromPolyData(vtkPolyData* polyData);

// 1-4 channel images of 8/16-bit unsigned or 32-bit float.
vtkSmartPointer<vtkImageData> toImageData(const cv::Mat& image);
cv::Mat toMat(vtkImageData* image);

} // namespace sb
