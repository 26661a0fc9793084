// SPDX-License-Identifier: BSD-3-Clause
#include "CityViewOptions.h"

#include "Commands.h"

#include "vtkBuildingQuery.h"
#include "vtkCamera.h"
#include "vtkCityView.h"
#include "vtkFieldData.h"
#include "vtkFocusStyleWeights.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

bool ParseList(
  const std::string& text, std::vector<double>& values, std::size_t count, bool optionalThird)
{
  values.clear();
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || !end || *end != '\0' || !std::isfinite(v))
      return false;
    values.push_back(v);
  }
  return values.size() == count || (optionalThird && values.size() == count - 1);
}

int Fail(const std::string& message, int code)
{
  std::cerr << "urbanlens: error: " << message << "\n";
  return code;
}

bool CityViewOptions::Given() const
{
  return !this->Focus.empty() || !this->FocusPoints.empty() || !this->FocusWhere.empty() ||
    !this->Landmarks.empty() || !this->LandmarkFile.empty() || !this->Metric.empty() ||
    !this->Zones.empty() || !this->RankZones.empty() || !this->Composition.empty() ||
    !this->MultiFocus.empty() || !this->Setup.empty();
}

void AddCityViewOptions(CLI::App& app, CityViewOptions& options)
{
  // Lists given as --focus A --focus B: each occurrence adds.
  auto each = [](CLI::Option* option) {
    option->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  };
  each(app.add_option("--focus", options.Focus, "a focus building (gml:id), repeatable")
         ->type_name("ID"));
  each(app
         .add_option(
           "--focus-point", options.FocusPoints, "a focus point in the file's CRS, repeatable")
         ->type_name("X,Y[,Z]"));
  each(app
         .add_option("--focus-where", options.FocusWhere,
           "every building whose attribute (as info --json lists) matches is a focus, repeatable")
         ->type_name("NAME=VALUE|NAME>N|NAME<N")
         ->check(CLI::Validator(
           [](std::string& v) {
             vtkNew<vtkBuildingQuery> query;
             std::string error;
             return query->SetQuery(v, error) ? std::string() : error;
           },
           "NAME=VALUE|NAME>N|NAME<N")));
  app.add_option("--setup", options.Setup, "a saved focus setup; options given beside it win")
    ->type_name("FILE.json");
  each(app.add_option("--landmark", options.Landmarks, "a landmark building (gml:id), repeatable")
         ->type_name("ID"));
  app.add_option("--landmarks", options.LandmarkFile, "landmark ids as a JSON list")
    ->type_name("FILE.json");
  app.add_option("--metric", options.Metric, "distance metric (default ground)")
    ->type_name("3d|ground|cityblock|rank");
  app.add_option("--zones", options.Zones, "zone distances in metres (default 30,90,200)")
    ->type_name("D0,D1,D2");
  app
    .add_option(
      "--rank-zones", options.RankZones, "buildings per zone for the rank metric (default 3,10,30)")
    ->type_name("N0,N1,N2");
  app
    .add_option("--composition", options.Composition,
      "style weights per point or per building (default point)")
    ->type_name("point|building");
  app
    .add_option("--multi-focus", options.MultiFocus,
      "how several foci combine (default nearest; paper: Eq. 3 as printed)")
    ->type_name("nearest|inverse|paper");
}

void CityViewFocus::Configure(vtkFocusStyleWeights* w) const
{
  for (const auto& id : this->Focus)
    w->AddFocusBuilding(id);
  for (const auto& p : this->LocalFocus)
    w->AddFocusPoint(p[0], p[1], p[2]);
  for (const auto& id : this->Landmarks)
    w->AddLandmark(id);
  w->SetMetric(this->Metric);
  w->SetZones(this->Zones[0], this->Zones[1], this->Zones[2]);
  w->SetRankZones(static_cast<int>(this->RankZones[0]), static_cast<int>(this->RankZones[1]),
    static_cast<int>(this->RankZones[2]));
  w->SetComposition(this->Composition);
  w->SetMultiFocus(this->MultiFocus);
}

int ParseCityViewOptions(const CityViewOptions& options, CityViewFocus& f)
{
  // A setup file gives the starting values; each option given beside it
  // replaces that key's value (a list option the whole list).
  vtkNew<vtkCityViewSetup> setup;
  if (!options.Setup.empty())
  {
    std::string error;
    if (!setup->Read(options.Setup, error))
      return Fail(error, ExitBadInput);
  }
  const vtkCityViewSetup::Settings& given = setup->GetSettings();
  auto either = [](const std::vector<std::string>& option, const std::vector<std::string>& key) {
    return option.empty() ? key : option;
  };
  f.Focus = either(options.Focus, given.FocusIds);
  f.Where = either(options.FocusWhere, given.FocusWhere);
  f.Landmarks = either(options.Landmarks, given.Landmarks);
  f.FocusPoints =
    options.FocusPoints.empty() ? given.FocusPoints : std::vector<std::vector<double>>();
  f.Metric = given.Metric;
  f.Composition = given.Composition;
  f.MultiFocus = given.MultiFocus;
  f.Zones.assign(given.Zones, given.Zones + 3);
  f.RankZones.assign(given.RankZones, given.RankZones + 3);
  f.Camera = given.View;
  f.ImportanceLOD = given.ImportanceLOD;
  for (const std::string& v : options.FocusPoints)
  {
    std::vector<double> numbers;
    if (!ParseList(v, numbers, 3, true))
      return Fail("--focus-point needs X,Y or X,Y,Z in the file's CRS, not '" + v + "'", ExitUsage);
    f.FocusPoints.push_back(numbers);
  }
  if (const std::string& v = options.Metric; !v.empty())
  {
    const char* names[] = { "3d", "ground", "cityblock", "rank" };
    f.Metric = -1;
    for (int m = 0; m < 4; ++m)
      if (v == names[m])
        f.Metric = m;
    if (f.Metric < 0)
      return Fail("--metric is 3d, ground, cityblock or rank, not '" + v + "'", ExitUsage);
  }
  if (const std::string& v = options.Zones; !v.empty())
  {
    std::vector<double>& zones = f.Zones;
    if (!ParseList(v, zones, 3) || !(zones[0] >= 0 && zones[0] < zones[1] && zones[1] < zones[2]))
      return Fail(
        "--zones needs D0,D1,D2 in metres with 0 <= D0 < D1 < D2, not '" + v + "'", ExitUsage);
  }
  if (const std::string& v = options.RankZones; !v.empty())
  {
    std::vector<double>& rankZones = f.RankZones;
    if (!ParseList(v, rankZones, 3) || rankZones[0] < 1 || rankZones[1] < 1 || rankZones[2] < 1 ||
      rankZones[0] > 1e6 || rankZones[1] > 1e6 || rankZones[2] > 1e6 ||
      rankZones[0] != std::floor(rankZones[0]) || rankZones[1] != std::floor(rankZones[1]) ||
      rankZones[2] != std::floor(rankZones[2]))
      return Fail(
        "--rank-zones needs N0,N1,N2, whole numbers of buildings from 1 to 1000000, not '" + v +
          "'",
        ExitUsage);
  }
  if (const std::string& v = options.Composition; !v.empty())
  {
    if (v != "point" && v != "building")
      return Fail("--composition is point or building, not '" + v + "'", ExitUsage);
    f.Composition =
      v == "point" ? vtkFocusStyleWeights::PerPoint : vtkFocusStyleWeights::PerBuilding;
  }
  if (const std::string& v = options.MultiFocus; !v.empty())
  {
    if (v != "nearest" && v != "inverse" && v != "paper")
      return Fail("--multi-focus is nearest, inverse or paper, not '" + v + "'", ExitUsage);
    f.MultiFocus = v == "nearest" ? vtkFocusStyleWeights::NearestFocus
      : v == "inverse"            ? vtkFocusStyleWeights::InverseDistance
                                  : vtkFocusStyleWeights::PaperWeights;
  }
  return 0;
}

int CheckCityViewFoci(const CityViewFocus& f)
{
  if (f.Focus.empty() && f.FocusPoints.empty() && f.Where.empty())
    return Fail(
      "no focus: give --focus ID, --focus-point X,Y[,Z] or --focus-where NAME=VALUE", ExitUsage);
  if (f.Focus.size() + f.FocusPoints.size() >
    static_cast<std::size_t>(vtkFocusStyleWeights::MaximumFocusPoints))
    return Fail(
      "at most " + std::to_string(vtkFocusStyleWeights::MaximumFocusPoints) + " foci", ExitUsage);
  return 0;
}

int ReadCityViewLandmarks(const CityViewOptions& options, const std::string& file, CityViewFocus& f)
{
  // Landmarks: --landmark ids, --landmarks FILE, and FILE.landmarks.json beside the data.
  const std::string besideData = file + ".landmarks.json";
  for (const std::string& path :
    { options.LandmarkFile, vtksys::SystemTools::FileExists(besideData, true) ? besideData : "" })
  {
    if (path.empty())
      continue;
    std::vector<std::string> ids;
    std::string error;
    if (!vtkFocusStyleWeights::ReadLandmarkFile(path, ids, error))
      return Fail(error, ExitBadInput);
    f.Landmarks.insert(f.Landmarks.end(), ids.begin(), ids.end());
  }
  return 0;
}

int ResolveCityViewFocus(
  const std::string& file, vtkPolyData* city, const double origin[3], CityViewFocus& f)
{
  {
    // A saved setup lists the landmarks of every source; reloaded beside the same sources, each
    // once.
    std::vector<std::string> unique;
    for (const std::string& id : f.Landmarks)
      if (std::find(unique.begin(), unique.end(), id) == unique.end())
        unique.push_back(id);
    f.Landmarks.swap(unique);
  }

  auto* ids = vtkStringArray::SafeDownCast(city->GetFieldData()->GetAbstractArray("BuildingIds"));
  f.NamedFocus = f.Focus; // before --focus-where adds
  for (const auto* list : { &f.NamedFocus, &f.Landmarks })
    for (const std::string& id : *list)
      if (!ids || ids->LookupValue(id) < 0)
        return Fail(file + ": no building with gml:id '" + id + "' (" +
            std::string(list == &f.NamedFocus ? "--focus" : "landmark") + "); the file has " +
            std::to_string(ids ? ids->GetNumberOfValues() : 0) + " buildings, e.g. " +
            (ids && ids->GetNumberOfValues() ? ids->GetValue(0) : std::string("none")),
          ExitBadInput); // as --building of the other commands: the file lacks it
  // Semantic foci: every building matching any query joins the focus buildings.
  f.Matched.clear();
  for (const std::string& text : f.Where)
  {
    vtkNew<vtkBuildingQuery> query;
    std::string error;
    std::vector<int> buildings;
    if (!query->SetQuery(text, error))
      return Fail("--focus-where " + error, ExitUsage);
    if (!query->Match(city->GetFieldData(), static_cast<int>(ids ? ids->GetNumberOfValues() : 0),
          buildings, error))
      return Fail(file + ": --focus-where " + text + ": " + error, ExitBadInput);
    f.Matched.emplace_back();
    for (int b : buildings)
    {
      const std::string& id = ids->GetValue(b);
      f.Matched.back().push_back(id);
      if (std::find(f.Focus.begin(), f.Focus.end(), id) == f.Focus.end())
        f.Focus.push_back(id);
    }
  }
  if (f.Focus.size() + f.FocusPoints.size() >
    static_cast<std::size_t>(vtkFocusStyleWeights::MaximumFocusPoints))
    return Fail(file + ": " + std::to_string(f.Focus.size() + f.FocusPoints.size()) +
        " foci (with those --focus-where matched); at most " +
        std::to_string(vtkFocusStyleWeights::MaximumFocusPoints),
      ExitUsage);

  // Focus points: CRS coordinates into the reader's local frame.
  auto* frame = vtkStringArray::SafeDownCast(city->GetFieldData()->GetAbstractArray("LocalFrame"));
  f.LocalFocus.clear();
  for (const auto& p : f.FocusPoints)
  {
    if (frame && frame->GetNumberOfValues() && frame->GetValue(0) != "shifted")
      return Fail(file + ": --focus-point needs a projected CRS (this file's local frame is '" +
          frame->GetValue(0) + "'); use --focus ID",
        ExitUsage);
    f.LocalFocus.push_back(
      { p[0] - origin[0], p[1] - origin[1], p.size() > 2 ? p[2] - origin[2] : 0.0 });
  }
  return 0;
}

void PlaceCityViewCamera(vtkCityView* cityView, vtkRenderer* renderer, const CityViewFocus& f,
  const std::vector<std::array<double, 3>>& centres, const double origin[3],
  const std::vector<double>& view)
{
  double target[3] = { 0, 0, 0 };
  for (const auto& c : centres)
    for (int k = 0; k < 3; ++k)
      target[k] += c[k] / centres.size();
  // By default the foci's centre is the middle of the view and the outer
  // zone around every focus fills it, seen from above at 45 degrees.
  double fit = 0.0;
  if (f.Metric != vtkFocusStyleWeights::BuildingRank)
    for (const auto& c : centres)
      fit =
        std::max(fit, f.Zones[2] + std::sqrt(vtkMath::Distance2BetweenPoints(c.data(), target)));
  const vtkCityViewSetup::Camera& camera = f.Camera;
  if (view.empty() && camera.Valid)
  {
    // The setup's camera, in CRS coordinates: into the local frame.
    vtkCamera* c = renderer->GetActiveCamera();
    c->SetPosition(camera.Position[0] - origin[0], camera.Position[1] - origin[1],
      camera.Position[2] - origin[2]);
    c->SetFocalPoint(camera.FocalPoint[0] - origin[0], camera.FocalPoint[1] - origin[1],
      camera.FocalPoint[2] - origin[2]);
    c->SetViewUp(camera.ViewUp);
    c->SetViewAngle(camera.ViewAngle);
    renderer->ResetCameraClippingRange();
  }
  else if (view.empty() && fit > 0.0)
    cityView->FrameZone(renderer, target, fit, 200.0, 45.0);
  else
    cityView->LookAt(renderer, target, view.empty() ? 200.0 : view[0],
      view.empty() ? 45.0 : view[1], view.empty() ? 0.0 : view[2], fit);
}
