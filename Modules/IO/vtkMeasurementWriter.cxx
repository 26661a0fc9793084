// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeasurementWriter.h"

#include "vtkObjectFactory.h"
#include "vtkUrbanLensFileSet.h"
#include "vtkUrbanLensLocalFrame.h"

#include "UrbanLensJson.h"
#include "vtk_jsoncpp.h"

#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>

vtkStandardNewMacro(vtkMeasurementWriter);

namespace
{
// Degrees need 9 decimals for millimetres, metres 3.
int Decimals(const vtkUrbanLensLocalFrame* frame)
{
  return frame->IsGeographic() ? 9 : 3;
}

// A coordinate or value rounded as the CSV writes it (millimetres or
// nano-degrees), as a JSON number.
Json::Value Rounded(double v, int decimals)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return Json::Value(std::strtod(text, nullptr));
}
}

bool vtkMeasurementWriter::WriteCSV(const std::string& file,
  const std::vector<Measurement>& measurements, const vtkUrbanLensLocalFrame* frame,
  std::string& error)
{
  std::ostringstream s;
  s << (frame->IsGeographic() ? "measurement,kind,value,unit,vertex,lat,lon,h\n"
                              : "measurement,kind,value,unit,vertex,x,y,z\n");
  for (std::size_t m = 0; m < measurements.size(); ++m)
  {
    const Measurement& e = measurements[m];
    for (std::size_t v = 0; v < e.Points.size(); ++v)
    {
      double c[3];
      frame->ToCRS(e.Points[v].data(), c);
      s << m + 1 << "," << (e.Area ? "area" : "distance") << "," << std::fixed
        << std::setprecision(3) << e.Value << "," << (e.Area ? "m2" : "m") << "," << v + 1
        << std::setprecision(Decimals(frame)) << "," << c[0] << "," << c[1] << ","
        << std::setprecision(3) << c[2] << "\n";
    }
  }
  return vtkUrbanLensFileSet::WriteText(file, s.str(), error);
}

bool vtkMeasurementWriter::WriteGeoJSON(const std::string& file,
  const std::vector<Measurement>& measurements, const vtkUrbanLensLocalFrame* frame,
  const std::string& srsName, std::string& error)
{
  Json::Value root;
  root["type"] = "FeatureCollection";
  root["crs"]["type"] = "name";
  root["crs"]["properties"]["name"] = urbanlens::json::Text(srsName);
  Json::Value& features = root["features"] = Json::Value(Json::arrayValue);
  for (const Measurement& e : measurements)
  {
    Json::Value f;
    f["type"] = "Feature";
    f["properties"]["kind"] = e.Area ? "area" : "distance";
    f["properties"]["value"] = Rounded(e.Value, 3);
    f["properties"]["unit"] = e.Area ? "m2" : "m";
    f["geometry"]["type"] = e.Area ? "Polygon" : "LineString";
    Json::Value line(Json::arrayValue);
    const std::size_t n = e.Points.size() + (e.Area && !e.Points.empty() ? 1 : 0); // rings close
    for (std::size_t v = 0; v < n; ++v)
    {
      double c[3];
      frame->ToCRS(e.Points[v % e.Points.size()].data(), c);
      // GeoJSON positions are longitude first.
      const double x = frame->IsGeographic() ? c[1] : c[0], y = frame->IsGeographic() ? c[0] : c[1];
      Json::Value position(Json::arrayValue);
      position.append(Rounded(x, Decimals(frame)));
      position.append(Rounded(y, Decimals(frame)));
      position.append(Rounded(c[2], 3));
      line.append(position);
    }
    if (e.Area)
    {
      Json::Value rings(Json::arrayValue);
      rings.append(line);
      f["geometry"]["coordinates"] = rings;
    }
    else
      f["geometry"]["coordinates"] = line;
    features.append(f);
  }
  return vtkUrbanLensFileSet::WriteText(file, urbanlens::json::Indented(root), error);
}
