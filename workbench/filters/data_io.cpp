#include "workbench/filters/data_io.h"

#include <algorithm>
#include <regex>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/vtk_conversions.h"
#include "workbench/filters/vtp_check.h"

namespace sb {

namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

[[noreturn]] void formatError(const std::string& path, const std::string& what) { throw Error(ErrorCode::FileFormat, path + ": " + what); }

// Reads an XML file from its bytes with the reader's errors and warnings
// captured: the first becomes the sb::Error.
template <class Reader> void readXml(Reader* reader, const std::string& path, const std::string& data) {
  reader->ReadFromInputStringOn();
  reader->SetInputString(data);
  std::string errors;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto* msg = static_cast<std::string*>(client);
    if (msg->empty() && call) *msg = static_cast<const char*>(call);
  });
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->AddObserver(vtkCommand::WarningEvent, onError);
  reader->Update();
  if (!errors.empty() || reader->GetErrorCode() != 0) {
    std::string first = errors.substr(0, errors.find('\n'));
    const auto colon = first.find("): ");
    if (colon != std::string::npos) first = first.substr(colon + 3);
    formatError(path, "VTK XML reader failed" + (first.empty() ? std::string() : ": " + first));
  }
}

template <class Writer> void writeXml(Writer* writer, vtkDataObject* data, const std::string& path) {
  writer->SetInputData(data);
  writer->WriteToOutputStringOn();
  if (!writer->Write()) throw Error(ErrorCode::IoError, "cannot write " + path + ": the VTK XML writer failed");
  atomicWriteFile(path, writer->GetOutputString());
}

// An ImageData file declares its size in WholeExtent; VTK allocates it before
// reading a byte. Even at zlib's best ratio (about 1032:1) a file cannot hold
// more than 1032 bytes per byte of file.
void checkVtiExtent(const std::string& path, const std::string& data) {
  if (data.find("<VTKFile") == std::string::npos || data.find("ImageData") == std::string::npos)
    formatError(path, "not a VTK XML ImageData file (no <VTKFile type=\"ImageData\">)");
  std::smatch m;
  static const std::regex extent(R"re(WholeExtent="\s*(-?\d+)\s+(-?\d+)\s+(-?\d+)\s+(-?\d+)\s+(-?\d+)\s+(-?\d+)\s*")re");
  const std::string head = data.substr(0, 4096);
  if (!std::regex_search(head, m, extent)) formatError(path, "no WholeExtent in the ImageData element");
  double points = 1;
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = std::stod(m[1 + 2 * axis]), hi = std::stod(m[2 + 2 * axis]);
    if (hi < lo) formatError(path, "WholeExtent " + m[0].str() + " is empty");
    points *= hi - lo + 1;
  }
  if (points > 1032.0 * static_cast<double>(data.size()))
    formatError(path, "WholeExtent declares " + std::to_string(static_cast<long long>(points)) + " points, more than a file of " +
                          std::to_string(data.size()) + " bytes can hold");
}

} // namespace

vtkSmartPointer<vtkPolyData> parseVtpPolyData(const std::string& path, const std::string& data) {
  if (data.find("<VTKFile") == std::string::npos || data.find("PolyData") == std::string::npos)
    formatError(path, "not a VTK XML PolyData file (no <VTKFile type=\"PolyData\">)");
  checkVtpSizes(path, data); // VTK allocates what the file declares before reading it
  vtkNew<vtkXMLPolyDataReader> reader;
  readXml(reader.Get(), path, data);
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

vtkSmartPointer<vtkPolyData> readPolyDataFile(const std::string& path) {
  if (fileExtension(path) == "vtp") {
    const std::string data = readFile(path);
    if (data.empty()) formatError(path, "empty file");
    return parseVtpPolyData(path, data);
  }
  return toPolyData(readMesh(path));
}

void writePolyDataFile(vtkPolyData* data, const std::string& path) {
  if (!data) throw Error(ErrorCode::Internal, "cannot write " + path + ": no data");
  if (fileExtension(path) == "vtp") {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetDataModeToBinary();
    return writeXml(w.Get(), data, path);
  }
  if (data->GetNumberOfPolys() == 0 || data->GetNumberOfLines() > 0 || data->GetNumberOfVerts() > 0)
    throw Error(ErrorCode::InvalidArgument, "cannot write " + path + ": the data are not a triangle mesh (" +
                                                std::to_string(data->GetNumberOfPolys()) + " polygons, " +
                                                std::to_string(data->GetNumberOfLines()) + " lines, " +
                                                std::to_string(data->GetNumberOfVerts()) + " vertices); write .vtp");
  writeMesh(fromPolyData(data), path);
}

vtkSmartPointer<vtkImageData> readImageDataFile(const std::string& path) {
  if (fileExtension(path) == "vti") {
    const std::string data = readFile(path);
    if (data.empty()) formatError(path, "empty file");
    checkVtiExtent(path, data);
    vtkNew<vtkXMLImageDataReader> reader;
    readXml(reader.Get(), path, data);
    vtkSmartPointer<vtkImageData> out = reader->GetOutput();
    return out;
  }
  return toImageData(readImage(path));
}

void writeImageDataFile(vtkImageData* image, const std::string& path) {
  if (!image) throw Error(ErrorCode::Internal, "cannot write " + path + ": no data");
  const std::string ext = fileExtension(path);
  if (ext == "vti") {
    vtkNew<vtkXMLImageDataWriter> w;
    w->SetDataModeToBinary();
    return writeXml(w.Get(), image, path);
  }
  const cv::Mat m = toMat(image);
  if (ext == "png" && m.depth() == CV_32F)
    throw Error(ErrorCode::InvalidArgument, "cannot write " + path + ": the image is floating point (a height map); write .vti or .tif");
  const auto ok = writableExtensions("vtkImageData");
  if (std::find(ok.begin(), ok.end(), ext) == ok.end())
    throw Error(ErrorCode::FileFormat, "cannot write image data as '." + ext + "' (writable: " + joined(ok) + ")");
  writeImage(path, m);
}

std::vector<std::string> readableExtensions(const std::string& dataType) {
  if (dataType == "vtkPolyData") return readableMeshExtensions();
  if (dataType == "vtkImageData") return {"vti", "png", "tif", "tiff", "pgm", "ppm", "jpg", "jpeg", "bmp", "gif"};
  return {};
}

std::vector<std::string> writableExtensions(const std::string& dataType) {
  if (dataType == "vtkPolyData") return writableMeshExtensions();
  if (dataType == "vtkImageData") return {"vti", "png", "tif", "tiff"};
  return {};
}

std::string dataTypeOfFile(const std::string& path) {
  const std::string ext = fileExtension(path);
  for (const char* type : {"vtkPolyData", "vtkImageData"}) {
    const auto exts = readableExtensions(type);
    if (std::find(exts.begin(), exts.end(), ext) != exts.end()) return type;
  }
  throw Error(ErrorCode::FileFormat, path + ": neither poly data (" + joined(readableExtensions("vtkPolyData")) + ") nor an image (" +
                                         joined(readableExtensions("vtkImageData")) + ")");
}

vtkSmartPointer<vtkDataObject> readDataFile(const std::string& path, const std::string& dataType) {
  if (dataType == "vtkPolyData") return readPolyDataFile(path);
  if (dataType == "vtkImageData") return readImageDataFile(path);
  throw Error(ErrorCode::InvalidArgument, "cannot read " + path + " as " + dataType + " (files hold vtkPolyData or vtkImageData)");
}

void writeDataFile(vtkDataObject* data, const std::string& path) {
  if (auto* pd = vtkPolyData::SafeDownCast(data)) return writePolyDataFile(pd, path);
  if (auto* im = vtkImageData::SafeDownCast(data)) return writeImageDataFile(im, path);
  throw Error(ErrorCode::InvalidArgument,
              "cannot write " + path + ": " + std::string(data ? data->GetClassName() : "no data") + " is not poly data or image data");
}

} // namespace sb
