#include "vtkFacadeRasters.h"

#include "vtkMCOPCameraTable.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <json/json.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <unistd.h>

vtkStandardNewMacro(vtkFacadeRasters);

namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}

bool vtkFacadeRasters::ReadRaster(const std::string& file, const std::string& channel, Raster& raster, std::string& error)
{
  raster = Raster();
  raster.File = file;
  if (::access(file.c_str(), R_OK) != 0)
  {
    error = file + ": cannot open raster";
    return false;
  }
  if (EndsWith(file, ".exr") || EndsWith(file, ".EXR"))
  {
    try
    {
      Imf::InputFile in(file.c_str());
      const Imath::Box2i dw = in.header().dataWindow();
      const int W = dw.max.x - dw.min.x + 1, H = dw.max.y - dw.min.y + 1;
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
      if (W <= 0 || H <= 0)
      {
        error = file + ": raster has size 0";
        return false;
      }
      std::vector<float> topDown(static_cast<std::size_t>(W) * H);
      Imf::FrameBuffer fb;
      fb.insert(use, Imf::Slice(Imf::FLOAT,
                       reinterpret_cast<char*>(topDown.data()) - (dw.min.x + dw.min.y * static_cast<std::ptrdiff_t>(W)) * sizeof(float),
                       sizeof(float), sizeof(float) * W));
      in.setFrameBuffer(fb);
      in.readPixels(dw.min.y, dw.max.y);
      raster.Width = W;
      raster.Height = H;
      raster.Values.resize(topDown.size());
      for (int j = 0; j < H; ++j)
        std::copy(&topDown[static_cast<std::size_t>(H - 1 - j) * W], &topDown[static_cast<std::size_t>(H - j) * W],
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
    vtkSmartPointer<vtkImageReader2> reader;
    reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(file.c_str()));
    if (!reader)
    {
      error = file + ": not an image format UrbanLens reads (OpenEXR, PNG, TIFF, ...)";
      return false;
    }
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkImageData* img = reader->GetOutput();
    vtkDataArray* s = img ? img->GetPointData()->GetScalars() : nullptr;
    int dims[3] = { 0, 0, 0 };
    if (img)
      img->GetDimensions(dims);
    if (!s || dims[0] <= 0 || dims[1] <= 0)
    {
      error = file + ": raster has size 0";
      return false;
    }
    if (s->GetNumberOfComponents() != 1)
    {
      error = file + ": raster has " + std::to_string(s->GetNumberOfComponents()) +
        " channels; a thematic raster has one";
      return false;
    }
    const double scale = s->GetDataTypeMax() > 1 && s->GetDataType() != VTK_FLOAT && s->GetDataType() != VTK_DOUBLE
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

bool vtkFacadeRasters::WriteRaster(const std::string& file, const Raster& raster, std::string& error)
{
  const int W = raster.Width, H = raster.Height;
  std::vector<float> topDown(raster.Values.size());
  for (int j = 0; j < H; ++j)
    std::copy(&raster.Values[static_cast<std::size_t>(j) * W], &raster.Values[static_cast<std::size_t>(j + 1) * W],
      &topDown[static_cast<std::size_t>(H - 1 - j) * W]);
  const std::string temporary = file + ".part" + std::to_string(::getpid());
  try
  {
    Imf::Header header(W, H);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    Imf::FrameBuffer fb;
    fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(topDown.data()), sizeof(float), sizeof(float) * W));
    Imf::OutputFile out(temporary.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(H);
  }
  catch (const std::exception& e)
  {
    std::remove(temporary.c_str());
    error = file + ": cannot write OpenEXR raster: " + e.what();
    return false;
  }
  if (std::rename(temporary.c_str(), file.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    error = file + ": cannot write raster";
    return false;
  }
  return true;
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
  this->Assignment.emplace_back(facadeRow, static_cast<int>(this->Rasters.size()) - 1);
  this->Modified();
}

const vtkFacadeRasters::Raster* vtkFacadeRasters::GetRasterOfFacade(vtkIdType facadeRow) const
{
  // Later assignments win, as in the index file.
  for (auto it = this->Assignment.rbegin(); it != this->Assignment.rend(); ++it)
    if (it->first == facadeRow)
      return &this->Rasters[it->second];
  return nullptr;
}

bool vtkFacadeRasters::Load(const std::string& indexFile, vtkTable* facades)
{
  this->Clear();
  std::ifstream in(indexFile);
  if (!in)
  {
    this->ErrorMessage = indexFile + ": cannot open raster index";
    return false;
  }
  Json::Value root;
  Json::CharReaderBuilder b;
  std::string errors;
  if (!Json::parseFromStream(b, in, &root, &errors) || !root["rasters"].isArray())
  {
    this->ErrorMessage = indexFile + ": not a raster index (a JSON object with a \"rasters\" list)";
    return false;
  }
  const std::size_t slash = indexFile.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string() : indexFile.substr(0, slash + 1);
  for (const Json::Value& e : root["rasters"])
  {
    std::string file = e["file"].asString();
    if (file.empty())
    {
      this->ErrorMessage = indexFile + ": an entry has no \"file\"";
      return false;
    }
    if (file[0] != '/')
      file = dir + file;
    std::vector<vtkIdType> rows;
    for (vtkIdType r = 0; r < facades->GetNumberOfRows(); ++r)
    {
      if (e.isMember("surface"))
      {
        if (facades->GetValueByName(r, "WallIds").ToString() == e["surface"].asString())
          rows.push_back(r);
      }
      else if (e.isMember("building") && e.isMember("facade"))
      {
        if (facades->GetValueByName(r, "BuildingId").ToString() == e["building"].asString() &&
          facades->GetValueByName(r, "FacadeIndex").ToInt() == e["facade"].asInt())
          rows.push_back(r);
      }
    }
    if (rows.empty())
    {
      this->ErrorMessage = indexFile + ": no façade for " +
        (e.isMember("surface") ? "surface gml:id '" + e["surface"].asString() + "'"
                               : "building '" + e["building"].asString() + "' façade " + e["facade"].asString());
      return false;
    }
    Raster raster;
    std::string error;
    if (!ReadRaster(file, e["channel"].asString(), raster, error))
    {
      this->ErrorMessage = error;
      return false;
    }
    this->Rasters.push_back(raster);
    for (vtkIdType r : rows)
      this->Assignment.emplace_back(r, static_cast<int>(this->Rasters.size()) - 1);
  }
  this->ErrorMessage.clear();
  return true;
}

void vtkFacadeRasters::BuildTextures(vtkTable* rig, vtkTable* facades, std::vector<float>& layers, int& width,
  int& height, int& count, std::vector<float>& frames) const
{
  auto col = [](vtkTable* t, const char* n) { return vtkDataArray::SafeDownCast(t->GetColumnByName(n)); };
  vtkDataArray* rows = col(rig, "FacadeRow");
  const vtkIdType n = rig->GetNumberOfRows();
  frames.assign(static_cast<std::size_t>(n) * vtkMCOPCameraTable::FacadeFrame::Floats, 0.0f);
  std::vector<const Raster*> used;
  width = height = 1;
  for (vtkIdType c = 0; c < n; ++c)
  {
    const vtkIdType row = static_cast<vtkIdType>(rows->GetTuple1(c));
    vtkMCOPCameraTable::FacadeFrame frame;
    double centre[3], right[3], up[3];
    col(facades, "Centre")->GetTuple(row, centre);
    col(facades, "Right")->GetTuple(row, right);
    col(facades, "Up")->GetTuple(row, up);
    const double w = col(facades, "Width")->GetTuple1(row), h = col(facades, "Height")->GetTuple1(row);
    for (int k = 0; k < 3; ++k)
    {
      frame.Origin[k] = centre[k] - 0.5 * w * right[k] - 0.5 * h * up[k];
      frame.Right[k] = right[k];
      frame.Up[k] = up[k];
    }
    frame.Width = w;
    frame.Height = h;
    // On-plane tolerance: the façade's own planarity plus 2 cm.
    vtkDataArray* planarity = col(facades, "Planarity");
    frame.Tolerance = (planarity ? planarity->GetTuple1(row) : 0.0) + 0.02;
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
    frame.Pack(&frames[static_cast<std::size_t>(c) * vtkMCOPCameraTable::FacadeFrame::Floats]);
  }
  count = std::max<int>(1, static_cast<int>(used.size()));
  layers.assign(static_cast<std::size_t>(width) * height * count, std::numeric_limits<float>::quiet_NaN());
  for (std::size_t l = 0; l < used.size(); ++l)
    for (int j = 0; j < used[l]->Height; ++j)
      for (int i = 0; i < used[l]->Width; ++i)
        layers[(l * height + j) * width + i] = used[l]->At(i, j);
}

void vtkFacadeRasters::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Rasters: " << this->Rasters.size() << "\n";
  os << indent << "Assigned façades: " << this->Assignment.size() << "\n";
}
