// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFacadeRasters.h"

#include "FacadeColumns.h"

#include "UrbanLensMCOPCameraTable.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUrbanLensFileSet.h"
#include "vtkUrbanLensImageReader.h"

#include "vtk_jsoncpp.h"
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <unistd.h>

vtkStandardNewMacro(vtkFacadeRasters);

namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}

bool vtkFacadeRasters::ReadRaster(
  const std::string& file, const std::string& channel, Raster& raster, std::string& error)
{
  return ReadRaster(file, channel, raster, error, DefaultMaximumPixels);
}

bool vtkFacadeRasters::ReadRaster(const std::string& file, const std::string& channel,
  Raster& raster, std::string& error, long long maximumPixels)
{
  raster = Raster();
  raster.File = file;
  // By type on the opened file: OpenEXR would block on a FIFO.
  if (!vtkUrbanLensImageReader::CheckRegularFile(file, error))
  {
    error = file + ": cannot open raster: " + error.substr(file.size() + 2);
    return false;
  }
  if (EndsWith(file, ".exr") || EndsWith(file, ".EXR"))
  {
    try
    {
      Imf::InputFile in(file.c_str());
      const Imath::Box2i dw = in.header().dataWindow();
      // 64-bit: a crafted data window overflows int.
      const long long W64 = static_cast<long long>(dw.max.x) - dw.min.x + 1;
      const long long H64 = static_cast<long long>(dw.max.y) - dw.min.y + 1;
      std::vector<std::string> names;
      for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it)
        names.emplace_back(it.name());
      std::string use = channel;
      if (use.empty())
      {
        if (names.size() != 1)
        {
          error = file + ": raster has " + std::to_string(names.size()) +
            " channels; a thematic raster has one (or name it with \"channel\")";
          return false;
        }
        use = names[0];
      }
      else if (!in.header().channels().findChannel(use))
      {
        error = file + ": raster has no channel '" + use + "'";
        return false;
      }
      if (W64 <= 0 || H64 <= 0)
      {
        error = file + ": raster has size 0";
        return false;
      }
      if (W64 * H64 > maximumPixels)
      {
        error = file + ": raster of " + std::to_string(W64) + " x " + std::to_string(H64) +
          " pixels exceeds the limit of " + std::to_string(maximumPixels);
        return false;
      }
      const int W = static_cast<int>(W64), H = static_cast<int>(H64);
      std::vector<float> topDown(static_cast<std::size_t>(W) * H);
      Imf::FrameBuffer fb;
      fb.insert(use,
        Imf::Slice(Imf::FLOAT,
          reinterpret_cast<char*>(topDown.data()) -
            (dw.min.x + dw.min.y * static_cast<std::ptrdiff_t>(W)) * sizeof(float),
          sizeof(float), sizeof(float) * W));
      in.setFrameBuffer(fb);
      in.readPixels(dw.min.y, dw.max.y);
      raster.Width = W;
      raster.Height = H;
      raster.Values.resize(topDown.size());
      for (int j = 0; j < H; ++j)
        std::copy(&topDown[static_cast<std::size_t>(H - 1 - j) * W],
          &topDown[static_cast<std::size_t>(H - j) * W],
          &raster.Values[static_cast<std::size_t>(j) * W]);
    }
    catch (const std::exception& e)
    {
      error = file + ": cannot read OpenEXR raster: " + e.what();
      return false;
    }
  }
  else
  {
    vtkNew<vtkImageData> img;
    if (!vtkUrbanLensImageReader::ReadImage(file, img, error, maximumPixels))
      return false;
    vtkDataArray* s = img->GetPointData()->GetScalars();
    int dims[3] = { 0, 0, 0 };
    img->GetDimensions(dims);
    // The safe reader returns 2-D images only; the check keeps the fill
    // below inside the W x H buffer whatever reader is behind it.
    if (!s || dims[0] <= 0 || dims[1] <= 0 || dims[2] != 1 ||
      s->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
    {
      error = file + ": raster has size 0 or is not 2-D";
      return false;
    }
    if (s->GetNumberOfComponents() != 1)
    {
      error = file + ": raster has " + std::to_string(s->GetNumberOfComponents()) +
        " channels; a thematic raster has one";
      return false;
    }
    const double scale =
      s->GetDataTypeMax() > 1 && s->GetDataType() != VTK_FLOAT && s->GetDataType() != VTK_DOUBLE
      ? 1.0 / s->GetDataTypeMax()
      : 1.0;
    raster.Width = dims[0];
    raster.Height = dims[1];
    raster.Values.resize(static_cast<std::size_t>(dims[0]) * dims[1]);
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
      raster.Values[i] = static_cast<float>(s->GetComponent(i, 0) * scale);
  }
  bool any = false;
  for (float v : raster.Values)
    any |= !std::isnan(v);
  if (!any)
  {
    error = file + ": raster holds no data (every value is NaN)";
    return false;
  }
  return true;
}

bool vtkFacadeRasters::WriteRaster(
  const std::string& file, const Raster& raster, std::string& error)
{
  const int W = raster.Width, H = raster.Height;
  std::vector<float> topDown(raster.Values.size());
  for (int j = 0; j < H; ++j)
    std::copy(&raster.Values[static_cast<std::size_t>(j) * W],
      &raster.Values[static_cast<std::size_t>(j + 1) * W],
      &topDown[static_cast<std::size_t>(H - 1 - j) * W]);
  auto write = [&](const std::string& temporary, std::string& message) {
    message = file + ": cannot write OpenEXR raster: "; // what OpenEXR throws follows
    Imf::Header header(W, H);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    Imf::FrameBuffer fb;
    fb.insert("Y",
      Imf::Slice(
        Imf::FLOAT, reinterpret_cast<char*>(topDown.data()), sizeof(float), sizeof(float) * W));
    Imf::OutputFile out(temporary.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(H);
    return true;
  };
  return vtkUrbanLensFileSet::WriteFile(file, std::string(), write, error);
}

void vtkFacadeRasters::Clear()
{
  this->Rasters.clear();
  this->Assignment.clear();
  this->Modified();
}

void vtkFacadeRasters::SetRaster(vtkIdType facadeRow, const Raster& raster)
{
  this->Rasters.push_back(raster);
  this->Assignment[facadeRow] = static_cast<int>(this->Rasters.size()) - 1;
  this->Modified();
}

const vtkFacadeRasters::Raster* vtkFacadeRasters::GetRasterOfFacade(vtkIdType facadeRow) const
{
  const auto it = this->Assignment.find(facadeRow);
  return it == this->Assignment.end() ? nullptr : &this->Rasters[it->second];
}

namespace
{
// The index's folder, with symbolic links resolved, ending in '/'.
bool RealFolder(const std::string& indexFile, std::string& folder)
{
  const std::size_t slash = indexFile.find_last_of('/');
  const std::string dir =
    slash == std::string::npos ? std::string(".") : indexFile.substr(0, slash + 1);
  char* real = ::realpath(dir.c_str(), nullptr);
  if (!real)
    return false;
  folder = std::string(real) + "/";
  std::free(real);
  return true;
}

bool HasParentStep(const std::string& path)
{
  std::size_t start = 0;
  while (start <= path.size())
  {
    const std::size_t end = std::min(path.find('/', start), path.size());
    if (path.compare(start, end - start, "..") == 0 && end - start == 2)
      return true;
    start = end + 1;
  }
  return false;
}

// A member that must be a string when present; "" when absent.
bool OptionalString(const Json::Value& e, const char* name, std::string& value)
{
  value.clear();
  if (!e.isMember(name))
    return true;
  if (!e[name].isString())
    return false;
  value = e[name].asString();
  return true;
}
}

bool vtkFacadeRasters::Load(const std::string& indexFile, vtkTable* facades)
{
  this->Clear();
  std::string error;
  if (!vtkUrbanLensImageReader::CheckRegularFile(indexFile, error))
  {
    this->ErrorMessage =
      indexFile + ": cannot read raster index: " + error.substr(indexFile.size() + 2);
    return false;
  }
  std::ifstream in(indexFile, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff bytes = in.tellg();
  in.seekg(0);
  if (!in || bytes > this->MaximumIndexBytes)
  {
    this->ErrorMessage = indexFile + ": raster index larger than " +
      std::to_string(this->MaximumIndexBytes) + " bytes (MaximumIndexBytes)";
    return false;
  }
  Json::Value root;
  Json::CharReaderBuilder b;
  b["stackLimit"] = 64; // an index is two levels deep; deep nesting is an attack
  std::string errors;
  bool parsed = false;
  try
  {
    parsed = Json::parseFromStream(b, in, &root, &errors);
  }
  catch (const std::exception& e) // jsoncpp throws past its stack limit
  {
    errors = e.what();
  }
  if (!parsed || !root.isObject() || !root.isMember("rasters") || !root["rasters"].isArray())
  {
    std::string reason = errors.empty() ? std::string() : errors.substr(0, errors.find('\n'));
    this->ErrorMessage = indexFile +
      ": not a raster index (a JSON object with a \"rasters\" list)" +
      (reason.empty() ? "" : ": " + reason);
    return false;
  }
  std::string folder;
  if (!RealFolder(indexFile, folder))
  {
    this->ErrorMessage = indexFile + ": cannot resolve the index's folder: " + std::strerror(errno);
    return false;
  }
  long long maxWidth = 1, maxHeight = 1, layers = 0;
  int number = 0;
  for (const Json::Value& e : root["rasters"])
  {
    ++number;
    const std::string where = indexFile + ": raster entry " + std::to_string(number);
    std::string file, surface, building, channel;
    if (!e.isObject())
    {
      this->ErrorMessage = where + " is not a JSON object";
      return false;
    }
    if (!e.isMember("file") || !e["file"].isString() || e["file"].asString().empty())
    {
      this->ErrorMessage = where + " has no \"file\" string";
      return false;
    }
    file = e["file"].asString();
    if (!OptionalString(e, "surface", surface) || !OptionalString(e, "building", building) ||
      !OptionalString(e, "channel", channel))
    {
      this->ErrorMessage = where + ": \"surface\", \"building\" and \"channel\" must be strings";
      return false;
    }
    const bool bySurface = e.isMember("surface");
    const bool byFacade = !bySurface && e.isMember("building") && e.isMember("facade");
    if (byFacade && (!e["facade"].isInt() || e["facade"].asInt() < 0))
    {
      this->ErrorMessage = where + ": \"facade\" must be a whole number >= 0";
      return false;
    }
    if (!bySurface && !byFacade)
    {
      this->ErrorMessage = where + " names neither a \"surface\" nor a \"building\" and \"facade\"";
      return false;
    }
    // Confined to the index's folder: an index from elsewhere must not read
    // arbitrary files of this machine.
    if (file[0] == '/' || HasParentStep(file) || file.find('\0') != std::string::npos)
    {
      this->ErrorMessage = where + ": raster path '" + file + "' leaves the index's folder";
      return false;
    }
    file = folder + file;
    if (char* real = ::realpath(file.c_str(), nullptr))
    {
      const std::string resolved(real);
      std::free(real);
      if (resolved.compare(0, folder.size(), folder) != 0)
      {
        this->ErrorMessage =
          where + ": raster path '" + e["file"].asString() + "' leaves the index's folder";
        return false;
      }
    }
    const int facade = byFacade ? e["facade"].asInt() : -1;
    std::vector<vtkIdType> rows;
    for (vtkIdType r = 0; r < facades->GetNumberOfRows(); ++r)
    {
      if (bySurface)
      {
        if (facades->GetValueByName(r, "WallIds").ToString() == surface)
          rows.push_back(r);
      }
      else if (facades->GetValueByName(r, "BuildingId").ToString() == building &&
        facades->GetValueByName(r, "FacadeIndex").ToInt() == facade)
        rows.push_back(r);
    }
    if (rows.empty())
    {
      this->ErrorMessage = indexFile + ": no façade for " +
        (bySurface ? "surface gml:id '" + surface + "'"
                   : "building '" + building + "' façade " + std::to_string(facade));
      return false;
    }
    Raster raster;
    if (!ReadRaster(file, channel, raster, error, this->MaximumPixels))
    {
      this->ErrorMessage = error;
      return false;
    }
    // BuildTextures packs all rasters into layers of the largest size.
    maxWidth = std::max<long long>(maxWidth, raster.Width);
    maxHeight = std::max<long long>(maxHeight, raster.Height);
    if (maxWidth * maxHeight * ++layers > this->MaximumTexturePixels)
    {
      this->ErrorMessage = indexFile + ": its rasters need " +
        std::to_string(maxWidth * maxHeight * layers) + " texture pixels, more than the limit of " +
        std::to_string(this->MaximumTexturePixels);
      this->Clear();
      return false;
    }
    this->Rasters.push_back(raster);
    for (vtkIdType r : rows)
      this->Assignment[r] = static_cast<int>(this->Rasters.size()) - 1;
  }
  this->ErrorMessage.clear();
  return true;
}

vtkImageData* vtkFacadeRasters::AddFacadeImage(vtkPartitionedDataSetCollection* collection,
  vtkTable* facades, vtkIdType row, int columns, int rows)
{
  if (!collection || !facades || row < 0 || row >= facades->GetNumberOfRows() || columns < 1 ||
    rows < 1)
    return nullptr;
  const urbanlens::FacadeColumns table(facades);
  vtkDataArray* bcol = vtkDataArray::SafeDownCast(facades->GetColumnByName("BuildingIndex"));
  if (!bcol || !facades->GetColumnByName("FacadeIndex") || !table.HasRectangle() || !table.Normal ||
    !facades->GetColumnByName("BuildingId"))
    return nullptr;
  const urbanlens::FacadeColumns::Rectangle f = table.Of(row);
  double n[3];
  table.Normal->GetTuple(row, n);
  vtkNew<vtkImageData> image;
  image->SetDimensions(columns + 1, rows + 1, 1);
  image->SetSpacing(f.Width / columns, f.Height / rows, 1.0);
  // The left-bottom corner, as BuildTextures gives it to the panorama's shader.
  image->SetOrigin(f.Corner);
  image->SetDirectionMatrix(
    f.Right[0], f.Up[0], n[0], f.Right[1], f.Up[1], n[1], f.Right[2], f.Up[2], n[2]);
  const std::string building = facades->GetValueByName(row, "BuildingId").ToString();
  const int facade = facades->GetValueByName(row, "FacadeIndex").ToInt();
  vtkFieldData* fd = image->GetFieldData();
  vtkNew<vtkIdTypeArray> rowArray;
  rowArray->SetName("FacadeRow");
  rowArray->InsertNextValue(row);
  fd->AddArray(rowArray);
  vtkNew<vtkIntArray> buildingIndex, facadeIndex;
  buildingIndex->SetName("BuildingIndex");
  buildingIndex->InsertNextValue(static_cast<int>(bcol->GetTuple1(row)));
  fd->AddArray(buildingIndex);
  facadeIndex->SetName("FacadeIndex");
  facadeIndex->InsertNextValue(facade);
  fd->AddArray(facadeIndex);
  vtkNew<vtkStringArray> id;
  id->SetName("BuildingId");
  id->InsertNextValue(building);
  fd->AddArray(id);
  const unsigned int block = collection->GetNumberOfPartitionedDataSets();
  collection->SetNumberOfPartitionedDataSets(block + 1);
  collection->SetPartition(block, 0, image);
  collection->GetMetaData(block)->Set(
    vtkCompositeDataSet::NAME(), (building + "_facade" + std::to_string(facade)).c_str());
  return image;
}

void vtkFacadeRasters::BuildTextures(vtkTable* rig, vtkTable* facades, std::vector<float>& layers,
  int& width, int& height, int& count, std::vector<float>& frames) const
{
  vtkDataArray* rows = vtkDataArray::SafeDownCast(rig->GetColumnByName("FacadeRow"));
  const urbanlens::FacadeColumns table(facades);
  const vtkIdType n = rig->GetNumberOfRows();
  frames.assign(static_cast<std::size_t>(n) * UrbanLensMCOPCameraTable::FacadeFrame::Floats, 0.0f);
  std::vector<const Raster*> used;
  width = height = 1;
  for (vtkIdType c = 0; c < n; ++c)
  {
    const vtkIdType row = static_cast<vtkIdType>(rows->GetTuple1(c));
    UrbanLensMCOPCameraTable::FacadeFrame frame;
    const urbanlens::FacadeColumns::Rectangle f = table.Of(row);
    for (int k = 0; k < 3; ++k)
    {
      frame.Origin[k] = f.Corner[k];
      frame.Right[k] = f.Right[k];
      frame.Up[k] = f.Up[k];
    }
    frame.Width = f.Width;
    frame.Height = f.Height;
    // On-plane tolerance: the façade's own planarity plus 2 cm.
    frame.Tolerance = table.PlanarityOf(row) + 0.02;
    const Raster* r = this->GetRasterOfFacade(row);
    if (r)
    {
      auto it = std::find(used.begin(), used.end(), r);
      frame.Layer = static_cast<int>(it - used.begin());
      if (it == used.end())
        used.push_back(r);
      frame.RasterSize[0] = r->Width;
      frame.RasterSize[1] = r->Height;
      width = std::max(width, r->Width);
      height = std::max(height, r->Height);
    }
    frame.Pack(
      &frames[static_cast<std::size_t>(c) * UrbanLensMCOPCameraTable::FacadeFrame::Floats]);
  }
  count = std::max<int>(1, static_cast<int>(used.size()));
  layers.assign(
    static_cast<std::size_t>(width) * height * count, std::numeric_limits<float>::quiet_NaN());
  for (std::size_t l = 0; l < used.size(); ++l)
    for (int j = 0; j < used[l]->Height; ++j)
      for (int i = 0; i < used[l]->Width; ++i)
        layers[(l * height + j) * width + i] = used[l]->At(i, j);
}

vtkIdType vtkFacadeRasters::ValueAt(
  vtkTable* facades, int building, const double p[3], float& value) const
{
  value = std::numeric_limits<float>::quiet_NaN();
  const urbanlens::FacadeColumns table(facades);
  vtkDataArray* bcol =
    facades ? vtkDataArray::SafeDownCast(facades->GetColumnByName("BuildingIndex")) : nullptr;
  if (!bcol || !table.HasRectangle())
    return -1;
  vtkIdType best = -1;
  double bestOff = VTK_DOUBLE_MAX, bestU = 0, bestV = 0;
  for (vtkIdType r = 0; r < facades->GetNumberOfRows(); ++r)
  {
    if (building >= 0 && static_cast<int>(bcol->GetTuple1(r)) != building)
      continue;
    const urbanlens::FacadeColumns::Rectangle f = table.Of(r);
    double d[3];
    for (int k = 0; k < 3; ++k)
      d[k] = p[k] - f.Corner[k];
    double n[3];
    vtkMath::Cross(f.Right, f.Up, n);
    const double a = vtkMath::Dot(d, f.Right), b = vtkMath::Dot(d, f.Up),
                 off = std::fabs(vtkMath::Dot(d, n));
    const double tolerance = std::max(0.05, table.PlanarityOf(r) + 0.02);
    if (off < tolerance && off < bestOff && a >= -1e-3 && a <= f.Width + 1e-3 && b >= -1e-3 &&
      b <= f.Height + 1e-3)
    {
      best = r;
      bestOff = off;
      bestU = a / f.Width;
      bestV = b / f.Height;
    }
  }
  if (best < 0)
    return -1;
  if (const Raster* raster = this->GetRasterOfFacade(best))
  {
    const int i =
      std::min(raster->Width - 1, std::max(0, static_cast<int>(std::floor(bestU * raster->Width))));
    const int j = std::min(
      raster->Height - 1, std::max(0, static_cast<int>(std::floor(bestV * raster->Height))));
    value = raster->At(i, j);
  }
  return best;
}

void vtkFacadeRasters::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumPixels: " << this->MaximumPixels << "\n";
  os << indent << "MaximumTexturePixels: " << this->MaximumTexturePixels << "\n";
  os << indent << "MaximumIndexBytes: " << this->MaximumIndexBytes << "\n";
  os << indent << "Rasters: " << this->Rasters.size() << "\n";
  os << indent << "Assigned façades: " << this->Assignment.size() << "\n";
}
