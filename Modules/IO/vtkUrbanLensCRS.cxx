// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensCRS.h"

#include "vtkObjectFactory.h"

#include <proj.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkUrbanLensCRS);

namespace
{
// The last run of digits in s, or 0.
int LastNumber(const std::string& s)
{
  std::size_t end = s.find_last_of("0123456789");
  if (end == std::string::npos)
  {
    return 0;
  }
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(s[begin - 1])))
  {
    --begin;
  }
  return std::stoi(s.substr(begin, std::min<std::size_t>(end - begin + 1, 9)));
}

// Number right after `key` in s (e.g. key "UTM" in "ETRS89_UTM32"), or 0.
int NumberAfter(const std::string& s, const std::string& key)
{
  std::size_t p = s.find(key);
  if (p == std::string::npos)
  {
    return 0;
  }
  p += key.size();
  int v = 0;
  bool any = false;
  while (p < s.size() && std::isdigit(static_cast<unsigned char>(s[p])) && v < 100000000)
  {
    v = v * 10 + (s[p] - '0');
    ++p;
    any = true;
  }
  return any ? v : 0;
}

std::string Upper(std::string s)
{
  for (char& c : s)
  {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return s;
}

PJ_CONTEXT* Ctx(void* p)
{
  return static_cast<PJ_CONTEXT*>(p);
}
PJ* Pj(void* p)
{
  return static_cast<PJ*>(p);
}

// Metres (or radians) per unit of a CRS's first axis; 0 where unknown.
double AxisUnitFactor(PJ_CONTEXT* ctx, PJ* crs, std::string* unitName)
{
  double factor = 0;
  PJ* cs = proj_crs_get_coordinate_system(ctx, crs);
  if (cs)
  {
    const char* name = nullptr;
    if (proj_cs_get_axis_count(ctx, cs) > 0 &&
      proj_cs_get_axis_info(
        ctx, cs, 0, nullptr, nullptr, nullptr, &factor, &name, nullptr, nullptr) &&
      unitName && name)
    {
      *unitName = name;
    }
    proj_destroy(cs);
  }
  return factor;
}
}

int vtkUrbanLensCRS::EPSGFromName(const std::string& name, bool* longitudeFirst)
{
  const std::string up = Upper(name);
  auto has = [&up](const char* s) { return up.find(s) != std::string::npos; };
  if (longitudeFirst)
  {
    *longitudeFirst = false;
  }
  // AdV (German surveying authorities) names: "<horizontal>*<vertical>[*<geoid>]".
  if (has("URN:ADV:CRS:"))
  {
    std::string horizontal = up.substr(up.find("URN:ADV:CRS:") + 12);
    horizontal = horizontal.substr(0, horizontal.find('*'));
    if (int zone = NumberAfter(horizontal, "ETRS89_UTM"))
      return 25800 + zone;
    if (int gk = NumberAfter(horizontal, "DHDN_3GK"))
      return 31464 + gk;
    if (horizontal.find("SOLDNER") != std::string::npos &&
      horizontal.find("BERLIN") != std::string::npos)
      return 3068;
    if (horizontal.find("ETRS89_LON-LAT") != std::string::npos)
    {
      if (longitudeFirst)
        *longitudeFirst = true;
      return 4258;
    }
    if (horizontal.find("ETRS89_LAT-LON") != std::string::npos)
      return 4258;
    if (horizontal.find("WGS84_LAT-LON") != std::string::npos)
      return 4326;
    return 0;
  }
  if (has("CRS84"))
  {
    if (longitudeFirst)
      *longitudeFirst = true;
    return 4326;
  }
  // Swiss, Dutch, French and a few common names written without a code.
  if (has("CH1903+") || has("LV95"))
    return 2056;
  if (has("CH1903") || has("LV03"))
    return 21781;
  if (has("RD NEW") || has("RDNEW") || has("AMERSFOORT"))
    return 28992;
  if (has("LAMBERT-93") || has("LAMBERT 93") || has("LAMBERT93"))
    return 2154;
  if (has("SOLDNER") && has("BERLIN"))
    return 3068;
  if (has("WGS84") || has("WGS 84"))
    return 4326;
  return 0;
}

vtkUrbanLensCRS::vtkUrbanLensCRS()
{
  PJ_CONTEXT* ctx = proj_context_create();
  // Failures are reported by this class, not on PROJ's stderr.
  proj_log_level(ctx, PJ_LOG_NONE);
  this->Context = ctx;
}

vtkUrbanLensCRS::~vtkUrbanLensCRS()
{
  this->Reset();
  proj_context_destroy(Ctx(this->Context));
}

void vtkUrbanLensCRS::Reset()
{
  if (this->Transform)
    proj_destroy(Pj(this->Transform));
  if (this->Horizontal)
    proj_destroy(Pj(this->Horizontal));
  this->Transform = nullptr;
  this->Horizontal = nullptr;
  this->Kind = Unknown;
  this->EPSG = 0;
  this->VerticalEPSG = 0;
  this->Zone = 0;
  this->LongitudeFirst = false;
  this->UnitFactor = 1.0;
  this->VerticalUnitFactor = 1.0;
  this->UnitName.clear();
  this->Name.clear();
  this->VerticalName.clear();
}

bool vtkUrbanLensCRS::SetSrsName(const std::string& srsName)
{
  this->Reset();
  this->SrsName = srsName;
  this->Modified();

  const std::string up = Upper(srsName);
  if (up.find("EPSG") != std::string::npos)
  {
    // Each "EPSG..." component names one code, up to the next component
    // (',', '&' or another "EPSG"); the first is the horizontal (or
    // compound) CRS, a second one the vertical CRS. "25832+5783" names both.
    std::size_t pos = 0;
    int codes[2] = { 0, 0 };
    int n = 0;
    while (n < 2 && (pos = up.find("EPSG", pos)) != std::string::npos)
    {
      std::size_t end =
        std::min({ up.find(',', pos), up.find('&', pos), up.find("EPSG", pos + 4) });
      std::string part =
        up.substr(pos + 4, end == std::string::npos ? std::string::npos : end - pos - 4);
      const std::size_t plus = part.find('+');
      if (plus != std::string::npos)
      {
        codes[n++] = LastNumber(part.substr(0, plus));
        if (n < 2)
          codes[n++] = LastNumber(part.substr(plus + 1));
      }
      else if (int code = LastNumber(part))
      {
        codes[n++] = code;
      }
      pos += 4;
    }
    this->EPSG = codes[0];
    this->VerticalEPSG = codes[1];
  }
  else
  {
    this->EPSG = EPSGFromName(srsName, &this->LongitudeFirst);
    if (up.find("URN:ADV:CRS:") != std::string::npos)
    {
      const std::size_t star = up.find('*');
      const std::string vertical = star == std::string::npos ? std::string() : up.substr(star + 1);
      if (vertical.find("DHHN2016") != std::string::npos)
        this->VerticalEPSG = 7837;
      else if (vertical.find("DHHN92") != std::string::npos)
        this->VerticalEPSG = 5783;
      else if (vertical.find("DHHN12") != std::string::npos)
        this->VerticalEPSG = 7699;
    }
  }
  if (!this->Define())
  {
    const int epsg = this->EPSG;
    const std::string name = this->SrsName;
    this->Reset();
    this->SrsName = name;
    this->EPSG = epsg; // kept for messages: a code PROJ does not know
    return false;
  }
  return true;
}

bool vtkUrbanLensCRS::Define()
{
  if (this->EPSG <= 0)
  {
    return false;
  }
  PJ_CONTEXT* ctx = Ctx(this->Context);
  PJ* crs = proj_create(ctx, ("EPSG:" + std::to_string(this->EPSG)).c_str());
  if (!crs || !proj_is_crs(crs))
  {
    if (crs)
      proj_destroy(crs);
    return false;
  }
  PJ* horizontal = crs;
  if (proj_get_type(crs) == PJ_TYPE_COMPOUND_CRS)
  {
    horizontal = proj_crs_get_sub_crs(ctx, crs, 0);
    PJ* vertical = proj_crs_get_sub_crs(ctx, crs, 1);
    if (vertical)
    {
      if (!this->VerticalEPSG)
      {
        const char* code = proj_get_id_code(vertical, 0);
        this->VerticalEPSG = code ? std::atoi(code) : 0;
      }
      proj_destroy(vertical);
    }
    proj_destroy(crs);
    if (!horizontal)
      return false;
  }
  this->Name = proj_get_name(horizontal) ? proj_get_name(horizontal) : "";
  const PJ_TYPE type = proj_get_type(horizontal);
  const bool geographic = type == PJ_TYPE_GEOGRAPHIC_2D_CRS || type == PJ_TYPE_GEOGRAPHIC_3D_CRS;
  if (!geographic && type != PJ_TYPE_PROJECTED_CRS)
  {
    // Geocentric, engineering or vertical-only: not a frame for building footprints.
    proj_destroy(horizontal);
    return false;
  }
  this->Horizontal = horizontal;

  const int c = this->EPSG;
  if (geographic)
    this->Kind = Geographic;
  else if (c >= 25828 && c <= 25838)
    this->Kind = UTM, this->Zone = c - 25800;
  else if (c >= 32601 && c <= 32660)
    this->Kind = UTM, this->Zone = c - 32600;
  else if (c >= 32701 && c <= 32760)
    this->Kind = UTM, this->Zone = c - 32700;
  else if (c >= 31466 && c <= 31469)
    this->Kind = GaussKrueger, this->Zone = c - 31464;
  else if (c == 3068)
    this->Kind = Soldner;
  else
    this->Kind = OtherProjected;

  if (geographic)
  {
    AxisUnitFactor(ctx, horizontal, &this->UnitName);
    this->UnitFactor = 1.0;
    this->VerticalUnitFactor = 1.0;
  }
  else
  {
    const double f = AxisUnitFactor(ctx, horizontal, &this->UnitName);
    this->UnitFactor = f > 0 ? f : 1.0;
    this->VerticalUnitFactor = this->UnitFactor;
  }
  if (this->VerticalEPSG)
  {
    PJ* vertical = proj_create(ctx, ("EPSG:" + std::to_string(this->VerticalEPSG)).c_str());
    if (vertical && proj_get_type(vertical) == PJ_TYPE_VERTICAL_CRS)
    {
      this->VerticalName = proj_get_name(vertical) ? proj_get_name(vertical) : "";
      const double f = AxisUnitFactor(ctx, vertical, nullptr);
      if (f > 0)
        this->VerticalUnitFactor = f;
    }
    if (vertical)
      proj_destroy(vertical);
  }

  // To WGS 84 latitude/longitude; normalised so that input and output are
  // easting/longitude first whatever the EPSG axis order.
  PJ* wgs84 = proj_create(ctx, "EPSG:4326");
  PJ* op =
    wgs84 ? proj_create_crs_to_crs_from_pj(ctx, horizontal, wgs84, nullptr, nullptr) : nullptr;
  if (wgs84)
    proj_destroy(wgs84);
  if (op)
  {
    PJ* normalized = proj_normalize_for_visualization(ctx, op);
    proj_destroy(op);
    this->Transform = normalized;
  }
  return true;
}

const char* vtkUrbanLensCRS::KindToString(int kind)
{
  switch (kind)
  {
    case UTM:
      return "utm";
    case GaussKrueger:
      return "gauss-krueger";
    case Soldner:
      return "soldner";
    case Geographic:
      return "geographic";
    case OtherProjected:
      return "projected";
    default:
      return "unknown";
  }
}

std::string vtkUrbanLensCRS::GetDescription() const
{
  if (this->Kind == Unknown)
  {
    return this->EPSG
      ? "unknown CRS (EPSG " + std::to_string(this->EPSG) + " not in PROJ's database)"
      : "unknown CRS";
  }
  std::ostringstream s;
  s << this->Name << " (EPSG " << this->EPSG << ")";
  if (this->VerticalEPSG)
  {
    s << " + " << (this->VerticalName.empty() ? "vertical CRS" : this->VerticalName) << " (EPSG "
      << this->VerticalEPSG << ")";
  }
  if (this->Kind != Geographic && this->UnitFactor != 1.0)
  {
    s << ", unit " << this->UnitName << " (" << this->UnitFactor << " m)";
  }
  return s.str();
}

bool vtkUrbanLensCRS::ToGeographic(const double crs[3], double latLonH[3]) const
{
  if (!this->Transform || !std::isfinite(crs[0]) || !std::isfinite(crs[1]))
  {
    return false;
  }
  // Geographic: latitude first; projected: easting first.
  const PJ_COORD in =
    this->Kind == Geographic ? proj_coord(crs[1], crs[0], 0, 0) : proj_coord(crs[0], crs[1], 0, 0);
  proj_errno_reset(Pj(this->Transform));
  PJ_COORD out = proj_trans(Pj(this->Transform), PJ_FWD, in);
  if (proj_errno(Pj(this->Transform)) != 0 || !std::isfinite(out.xy.x) ||
    !std::isfinite(out.xy.y) || std::fabs(out.xy.y) > 90.0 || std::fabs(out.xy.x) > 360.0)
  {
    return false;
  }
  latLonH[0] = out.xy.y;
  latLonH[1] = out.xy.x;
  latLonH[2] = crs[2];
  return true;
}

bool vtkUrbanLensCRS::GetAreaOfUse(double wsen[4]) const
{
  if (!this->Horizontal)
  {
    return false;
  }
  return proj_get_area_of_use(Ctx(this->Context), Pj(this->Horizontal), &wsen[0], &wsen[1],
           &wsen[2], &wsen[3], nullptr) &&
    wsen[0] > -1000;
}

void vtkUrbanLensCRS::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SrsName: " << this->SrsName << "\n";
  os << indent << "Kind: " << KindToString(this->Kind) << "\n";
  os << indent << "EPSG: " << this->EPSG << "\n";
  os << indent << "VerticalEPSG: " << this->VerticalEPSG << "\n";
  os << indent << "Zone: " << this->Zone << "\n";
  os << indent << "LongitudeFirst: " << (this->LongitudeFirst ? "yes" : "no") << "\n";
  os << indent << "UnitFactor: " << this->UnitFactor << " (" << this->UnitName << ")\n";
  os << indent << "VerticalUnitFactor: " << this->VerticalUnitFactor << "\n";
  os << indent << "Description: " << this->GetDescription() << "\n";
}
