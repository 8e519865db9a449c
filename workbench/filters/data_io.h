#pragma once
// Pipeline data in files: what a filter's port holds (vtkPolyData or
// vtkImageData) read from or written to a file chosen by its extension, with
// every array kept where the format can hold it. `sketchbench filter` and
// `sketchbench pipeline run` read their inputs and write their outputs here.
//
//   poly data   .vtp: points, cells of every kind, point, cell and field arrays
//               .obj .ply .stl .off (.gltf write only): a triangle mesh (mesh_io.h)
//   image data  .vti: every point array (a height map and its mask)
//               .png .tif .jpg .pgm .gif (read), .png .tif (write): the scalars (image_io.h)
//
// Sizes declared by a file are checked against its length before VTK
// allocates them (vtp_check.h); any problem is an sb::Error naming the file.
// Writes are atomic.
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

class vtkDataObject;
class vtkImageData;
class vtkPolyData;

namespace sb {

// A VTP file's whole poly data from its bytes `data` (read from `path`).
vtkSmartPointer<vtkPolyData> parseVtpPolyData(const std::string& path, const std::string& data);

vtkSmartPointer<vtkPolyData> readPolyDataFile(const std::string& path);
void writePolyDataFile(vtkPolyData* data, const std::string& path);
vtkSmartPointer<vtkImageData> readImageDataFile(const std::string& path);
void writeImageDataFile(vtkImageData* image, const std::string& path);

// The extensions each port data type is read from and written to, and the
// data type a file holds by its extension (throws sb::Error, FileFormat,
// naming both lists for an extension of neither).
std::vector<std::string> readableExtensions(const std::string& dataType);
std::vector<std::string> writableExtensions(const std::string& dataType); // empty for another type
std::string dataTypeOfFile(const std::string& path);

// By the data type of a port ("vtkPolyData", "vtkImageData"); throws sb::Error
// (InvalidArgument) for another type.
vtkSmartPointer<vtkDataObject> readDataFile(const std::string& path, const std::string& dataType);
// By the object's class.
void writeDataFile(vtkDataObject* data, const std::string& path);

} // namespace sb
