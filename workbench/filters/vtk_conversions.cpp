#include "workbench/filters/vtk_conversions.h"

#include <cstring>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedShortArray.h>

#include "algorithms/core/error.h"

namespace sb {

vtkSmartPointer<vtkPolyData> toPolyData(const TriMesh& mesh) {
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v) pts->SetPoint(v, mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2));
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(mesh.faceCount(), 3 * mesh.faceCount());
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const vtkIdType ids[3] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
    polys->InsertNextCell(3, ids);
  }
  pd->SetPolys(polys);
  if (mesh.hasNormals()) {
    vtkNew<vtkFloatArray> n;
    n->SetName("Normals");
    n->SetNumberOfComponents(3);
    n->SetNumberOfTuples(mesh.vertexCount());
    for (int v = 0; v < mesh.vertexCount(); ++v)
      n->SetTuple3(v, mesh.N(v, 0), mesh.N(v, 1), mesh.N(v, 2));
    pd->GetPointData()->SetNormals(n);
  }
  for (const auto& [name, values] : mesh.fields) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfTuples(values.size());
    for (Eigen::Index i = 0; i < values.size(); ++i) a->SetValue(i, values[i]);
    pd->GetPointData()->AddArray(a);
  }
  return pd;
}

PolygonSoup polygonSoupFromPolyData(vtkPolyData* pd) {
  if (!pd) throw Error(ErrorCode::InvalidArgument, "no poly data");
  PolygonSoup soup;
  const vtkIdType np = pd->GetNumberOfPoints();
  soup.points.resize(static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    pd->GetPoint(i, p);
    soup.points[static_cast<std::size_t>(i)] = {p[0], p[1], p[2]};
  }
  vtkNew<vtkIdList> ids;
  if (vtkCellArray* polys = pd->GetPolys()) {
    for (polys->InitTraversal(); polys->GetNextCell(ids);) {
      std::vector<int> poly(static_cast<std::size_t>(ids->GetNumberOfIds()));
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) poly[static_cast<std::size_t>(k)] = static_cast<int>(ids->GetId(k));
      soup.polygons.push_back(std::move(poly));
    }
  }
  if (vtkCellArray* strips = pd->GetStrips()) {
    for (strips->InitTraversal(); strips->GetNextCell(ids);)
      for (vtkIdType k = 0; k + 2 < ids->GetNumberOfIds(); ++k) {
        // Alternate the winding so every triangle of the strip faces the same way.
        const int a = static_cast<int>(ids->GetId(k)), b = static_cast<int>(ids->GetId(k + 1)),
                  c = static_cast<int>(ids->GetId(k + 2));
        soup.polygons.push_back(k % 2 == 0 ? std::vector<int>{a, b, c} : std::vector<int>{b, a, c});
      }
  }
  return soup;
}

TriMesh fromPolyData(vtkPolyData* pd) {
  TriMesh mesh = triangulate(polygonSoupFromPolyData(pd));
  vtkPointData* point = pd->GetPointData();
  const vtkIdType np = pd->GetNumberOfPoints();
  if (vtkDataArray* n = point->GetNormals(); n && n->GetNumberOfComponents() == 3 && n->GetNumberOfTuples() == np) {
    mesh.N.resize(np, 3);
    for (vtkIdType i = 0; i < np; ++i) {
      double t[3];
      n->GetTuple(i, t);
      mesh.N.row(i) << t[0], t[1], t[2];
    }
  }
  for (int a = 0; a < point->GetNumberOfArrays(); ++a) {
    vtkDataArray* arr = point->GetArray(a);
    if (!arr || !arr->GetName() || arr->GetNumberOfComponents() != 1 || arr->GetNumberOfTuples() != np) continue;
    Eigen::VectorXd f(np);
    for (vtkIdType i = 0; i < np; ++i) f[i] = arr->GetTuple1(i);
    mesh.fields[arr->GetName()] = f;
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> polylinesToPolyData(const std::vector<Polyline3>& curves) {
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  for (const auto& c : curves) {
    std::vector<vtkIdType> ids;
    for (const auto& q : c.points) ids.push_back(pts->InsertNextPoint(q.x(), q.y(), q.z()));
    if (c.closed && !ids.empty()) ids.push_back(ids.front());
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  pd->SetPoints(pts);
  pd->SetLines(cells);
  return pd;
}

std::vector<Polyline2> polylines2FromPolyData(vtkPolyData* polyData) {
  std::vector<Polyline2> out;
  if (!polyData || !polyData->GetLines()) return out;
  vtkCellArray* lines = polyData->GetLines();
  vtkNew<vtkIdList> ids;
  lines->InitTraversal();
  while (lines->GetNextCell(ids)) {
    Polyline2 l;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double p[3];
      polyData->GetPoint(ids->GetId(k), p);
      l.points.emplace_back(p[0], p[1]);
    }
    out.push_back(std::move(l));
  }
  return out;
}

vtkSmartPointer<vtkImageData> toImageData(const cv::Mat& image) {
  if (image.empty()) throw Error(ErrorCode::InvalidArgument, "cannot convert an empty image");
  const int channels = image.channels();
  if (channels < 1 || channels > 4) throw Error(ErrorCode::InvalidArgument, "images must have 1 to 4 channels");
  int vtkType = 0;
  switch (image.depth()) {
  case CV_8U: vtkType = VTK_UNSIGNED_CHAR; break;
  case CV_16U: vtkType = VTK_UNSIGNED_SHORT; break;
  case CV_32F: vtkType = VTK_FLOAT; break;
  default: throw Error(ErrorCode::InvalidArgument, "only 8-bit, 16-bit unsigned and 32-bit float images convert to VTK");
  }
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(image.cols, image.rows, 1);
  img->AllocateScalars(vtkType, channels);
  const std::size_t rowBytes = image.cols * image.elemSize();
  auto* dst = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < image.rows; ++y) // VTK row 0 is the bottom
    std::memcpy(dst + static_cast<std::size_t>(image.rows - 1 - y) * rowBytes, image.ptr(y), rowBytes);
  return img;
}

cv::Mat toMat(vtkImageData* img) {
  if (!img) throw Error(ErrorCode::InvalidArgument, "no image data");
  int dims[3];
  img->GetDimensions(dims);
  const int channels = img->GetNumberOfScalarComponents();
  int depth = 0;
  switch (img->GetScalarType()) {
  case VTK_UNSIGNED_CHAR: depth = CV_8U; break;
  case VTK_UNSIGNED_SHORT: depth = CV_16U; break;
  case VTK_FLOAT: depth = CV_32F; break;
  default: throw Error(ErrorCode::InvalidArgument, "unsupported VTK image scalar type");
  }
  if (dims[2] != 1 || channels < 1 || channels > 4)
    throw Error(ErrorCode::InvalidArgument, "only 2D images with 1-4 components convert to cv::Mat");
  cv::Mat out(dims[1], dims[0], CV_MAKETYPE(depth, channels));
  const std::size_t rowBytes = out.cols * out.elemSize();
  const auto* src = static_cast<const unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < out.rows; ++y)
    std::memcpy(out.ptr(y), src + static_cast<std::size_t>(out.rows - 1 - y) * rowBytes, rowBytes);
  return out;
}

} // namespace sb
