// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeasurementWriter.h"

#include "vtkObjectFactory.h"
#include "vtkUrbanLensFileSet.h"
#include "vtkUrbanLensLocalFrame.h"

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

std::string JsonString(const std::string& s)
{
  std::string out = "\"";
  for (const char c : s)
  {
    if (c == '"' || c == '\\')
      out += '\\';
    if (static_cast<unsigned char>(c) < 0x20)
      continue; // a CRS name has no control characters worth keeping
    out += c;
  }
  return out + "\"";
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
  std::ostringstream s;
  s << "{\"type\": \"FeatureCollection\",\n \"crs\": {\"type\": \"name\", \"properties\": "
       "{\"name\": "
    << JsonString(srsName) << "}},\n \"features\": [";
  for (std::size_t m = 0; m < measurements.size(); ++m)
  {
    const Measurement& e = measurements[m];
    s << (m ? ",\n" : "\n") << "  {\"type\": \"Feature\", \"properties\": {\"kind\": \""
      << (e.Area ? "area" : "distance") << "\", \"value\": " << std::fixed << std::setprecision(3)
      << e.Value << ", \"unit\": \"" << (e.Area ? "m2" : "m") << "\"}, \"geometry\": {\"type\": \""
      << (e.Area ? "Polygon" : "LineString") << "\", \"coordinates\": " << (e.Area ? "[[" : "[");
    const std::size_t n = e.Points.size() + (e.Area && !e.Points.empty() ? 1 : 0); // rings close
    for (std::size_t v = 0; v < n; ++v)
    {
      double c[3];
      frame->ToCRS(e.Points[v % e.Points.size()].data(), c);
      // GeoJSON positions are longitude first.
      const double x = frame->IsGeographic() ? c[1] : c[0], y = frame->IsGeographic() ? c[0] : c[1];
      s << (v ? ", " : "") << "[" << std::setprecision(Decimals(frame)) << x << ", " << y << ", "
        << std::setprecision(3) << c[2] << "]";
    }
    s << (e.Area ? "]]" : "]") << "}}";
  }
  s << "\n ]}\n";
  return vtkUrbanLensFileSet::WriteText(file, s.str(), error);
}
