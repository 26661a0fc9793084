#include "vtkUrbanLensCRS.h"

#include "vtkObjectFactory.h"

#include <GeographicLib/CassiniSoldner.hpp>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/TransverseMercator.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <cctype>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkUrbanLensCRS);

namespace
{
// Bessel 1841, the ellipsoid of the German DHDN datum.
constexpr double BesselA = 6377397.155;
constexpr double BesselF = 1.0 / 299.1528128;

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
  return std::stoi(s.substr(begin, end - begin + 1));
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
  while (p < s.size() && std::isdigit(static_cast<unsigned char>(s[p])))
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

bool IsGeographicCode(int code)
{
  switch (code)
  {
    case 4326: // WGS 84
    case 4258: // ETRS89
    case 4979: // WGS 84 3D
    case 4937: // ETRS89 3D
    case 6668: // JGD2011
    case 6697: // JGD2011 + JGD2011 height
    case 4612: // JGD2000
      return true;
    default:
      return false;
  }
}

const char* VerticalName(int code)
{
  switch (code)
  {
    case 5783: return "DHHN92 height";
    case 7837: return "DHHN2016 height";
    case 5709: return "NAP height";
    case 6695: return "JGD2011 (vertical) height";
    case 5703: return "NAVD88 height";
    default: return nullptr;
  }
}
}

bool vtkUrbanLensCRS::SetSrsName(const std::string& srsName)
{
  this->SrsName = srsName;
  this->Kind = Unknown;
  this->EPSG = 0;
  this->VerticalEPSG = 0;
  this->Zone = 0;
  this->South = false;
  this->Modified();

  const std::string up = Upper(srsName);
  if (up.find("EPSG") != std::string::npos)
  {
    // Every "EPSG..." component up to the next ',' names one code; the first
    // is the horizontal (or compound) CRS, a second one the vertical CRS.
    std::size_t pos = 0;
    int codes[2] = { 0, 0 };
    int n = 0;
    while (n < 2 && (pos = up.find("EPSG", pos)) != std::string::npos)
    {
      std::size_t end = up.find(',', pos);
      std::string part = up.substr(pos + 4, end == std::string::npos ? std::string::npos : end - pos - 4);
      int code = LastNumber(part);
      if (code > 0)
      {
        codes[n++] = code;
      }
      pos += 4;
    }
    this->EPSG = codes[0];
    this->VerticalEPSG = codes[1];
  }
  else if (up.find("URN:ADV:CRS:") != std::string::npos)
  {
    // AdV (German surveying authorities) names: "<horizontal>*<vertical>[*<geoid>]".
    std::string horizontal = up.substr(up.find("URN:ADV:CRS:") + 12);
    std::string vertical;
    std::size_t star = horizontal.find('*');
    if (star != std::string::npos)
    {
      vertical = horizontal.substr(star + 1);
      horizontal = horizontal.substr(0, star);
    }
    if (int zone = NumberAfter(horizontal, "ETRS89_UTM"))
    {
      this->EPSG = 25800 + zone;
    }
    else if (int gk = NumberAfter(horizontal, "DHDN_3GK"))
    {
      this->EPSG = 31464 + gk;
    }
    else if (horizontal.find("ETRS89_LAT-LON") != std::string::npos ||
      horizontal.find("ETRS89_LON-LAT") != std::string::npos)
    {
      this->EPSG = 4258;
    }
    if (vertical.find("DHHN2016") != std::string::npos)
    {
      this->VerticalEPSG = 7837;
    }
    else if (vertical.find("DHHN92") != std::string::npos)
    {
      this->VerticalEPSG = 5783;
    }
  }
  this->Classify();
  return this->Kind != Unknown;
}

void vtkUrbanLensCRS::Classify()
{
  const int c = this->EPSG;
  if (c >= 25828 && c <= 25838)
  {
    this->Kind = UTM;
    this->Zone = c - 25800;
  }
  else if (c >= 32601 && c <= 32660)
  {
    this->Kind = UTM;
    this->Zone = c - 32600;
  }
  else if (c >= 32701 && c <= 32760)
  {
    this->Kind = UTM;
    this->Zone = c - 32700;
    this->South = true;
  }
  else if (c >= 31466 && c <= 31469)
  {
    this->Kind = GaussKrueger;
    this->Zone = c - 31464;
  }
  else if (c == 3068)
  {
    this->Kind = Soldner;
  }
  else if (IsGeographicCode(c))
  {
    this->Kind = Geographic;
  }
  else if (c > 0)
  {
    this->Kind = OtherProjected;
  }
  else
  {
    this->Kind = Unknown;
  }
}

const char* vtkUrbanLensCRS::KindToString(int kind)
{
  switch (kind)
  {
    case UTM: return "utm";
    case GaussKrueger: return "gauss-krueger";
    case Soldner: return "soldner";
    case Geographic: return "geographic";
    case OtherProjected: return "projected";
    default: return "unknown";
  }
}

std::string vtkUrbanLensCRS::GetDescription() const
{
  std::ostringstream s;
  switch (this->Kind)
  {
    case UTM:
      s << (this->EPSG < 30000 ? "ETRS89" : "WGS 84") << " / UTM zone " << this->Zone
        << (this->South ? "S" : "N");
      break;
    case GaussKrueger:
      s << "DHDN / 3-degree Gauss-Kruger zone " << this->Zone;
      break;
    case Soldner:
      s << "DHDN / Soldner Berlin";
      break;
    case Geographic:
      s << "geographic latitude/longitude";
      break;
    case OtherProjected:
      s << "projected CRS (no conversion to latitude/longitude)";
      break;
    default:
      return "unknown CRS";
  }
  s << " (EPSG " << this->EPSG << ")";
  if (this->VerticalEPSG)
  {
    const char* v = VerticalName(this->VerticalEPSG);
    s << " + " << (v ? v : "vertical CRS") << " (EPSG " << this->VerticalEPSG << ")";
  }
  return s.str();
}

bool vtkUrbanLensCRS::CanConvertToGeographic() const
{
  return this->Kind == UTM || this->Kind == GaussKrueger || this->Kind == Soldner ||
    this->Kind == Geographic;
}

namespace
{
// DHDN (Bessel) geodetic -> ETRS89 geodetic with the 7-parameter Helmert
// transformation EPSG 1776 "DHDN to ETRS89 (2)" (position vector convention:
// tx 598.1 m, ty 73.7 m, tz 418.2 m, rx 0.202", ry 0.045", rz -2.455",
// scale 6.7 ppm; stated accuracy about 3 m over Germany).
void DHDNToETRS89(double& lat, double& lon, double& h)
{
  static const GeographicLib::Geocentric bessel(BesselA, BesselF);
  const GeographicLib::Geocentric& grs80 = GeographicLib::Geocentric::WGS84();
  double X, Y, Z;
  bessel.Forward(lat, lon, h, X, Y, Z);
  const double as = M_PI / (180.0 * 3600.0);
  const double rx = 0.202 * as, ry = 0.045 * as, rz = -2.455 * as, ds = 6.7e-6;
  const double X2 = 598.1 + (1 + ds) * (X - rz * Y + ry * Z);
  const double Y2 = 73.7 + (1 + ds) * (rz * X + Y - rx * Z);
  const double Z2 = 418.2 + (1 + ds) * (-ry * X + rx * Y + Z);
  grs80.Reverse(X2, Y2, Z2, lat, lon, h);
}
}

bool vtkUrbanLensCRS::ToGeographic(const double crs[3], double latLonH[3]) const
{
  try
  {
    switch (this->Kind)
    {
      case UTM:
        GeographicLib::UTMUPS::Reverse(
          this->Zone, !this->South, crs[0], crs[1], latLonH[0], latLonH[1]);
        latLonH[2] = crs[2];
        return true;
      case GaussKrueger:
      {
        static const GeographicLib::TransverseMercator tm(BesselA, BesselF, 1.0);
        const double falseEasting = this->Zone * 1.0e6 + 500000.0;
        tm.Reverse(3.0 * this->Zone, crs[0] - falseEasting, crs[1], latLonH[0], latLonH[1]);
        double h = crs[2];
        DHDNToETRS89(latLonH[0], latLonH[1], h);
        latLonH[2] = crs[2]; // heights stay in the file's vertical datum
        return true;
      }
      case Soldner:
      {
        // EPSG 3068: origin 52°25'07.1338"N 13°37'35.5454"E, false easting
        // 40000 m, false northing 10000 m, on Bessel 1841.
        const double lat0 = 52.0 + 25.0 / 60 + 7.1338 / 3600;
        const double lon0 = 13.0 + 37.0 / 60 + 35.5454 / 3600;
        const GeographicLib::CassiniSoldner cs(lat0, lon0, GeographicLib::Geodesic(BesselA, BesselF));
        cs.Reverse(crs[0] - 40000.0, crs[1] - 10000.0, latLonH[0], latLonH[1]);
        double h = crs[2];
        DHDNToETRS89(latLonH[0], latLonH[1], h);
        latLonH[2] = crs[2];
        return true;
      }
      case Geographic:
        latLonH[0] = crs[0];
        latLonH[1] = crs[1];
        latLonH[2] = crs[2];
        return std::isfinite(crs[0]) && std::isfinite(crs[1]) && std::fabs(crs[0]) <= 90.0;
      default:
        return false;
    }
  }
  catch (const std::exception&)
  {
    // GeographicLib throws for coordinates outside the zone's valid range.
    return false;
  }
}

void vtkUrbanLensCRS::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SrsName: " << this->SrsName << "\n";
  os << indent << "Kind: " << KindToString(this->Kind) << "\n";
  os << indent << "EPSG: " << this->EPSG << "\n";
  os << indent << "VerticalEPSG: " << this->VerticalEPSG << "\n";
  os << indent << "Zone: " << this->Zone << (this->South ? " (south)" : "") << "\n";
  os << indent << "Description: " << this->GetDescription() << "\n";
}
