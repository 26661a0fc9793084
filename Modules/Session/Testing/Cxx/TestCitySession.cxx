// SPDX-License-Identifier: BSD-3-Clause
// vtkCitySession on the shipped models: the reader chosen by extension and
// content, bad files refused with a message naming them, LoD, CRS and
// building selection reaching the reader, the building index against the
// file's own text, messages and progress passed on, and façades and rigs
// made once and kept.
#include "vtkCitySession.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCityJSONBuildingReader.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFacadeExtractor.h"
#include "vtkFieldData.h"
#include "vtkMCOPCameraRig.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkUrbanLensCRS.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace
{
std::string DataFile(const std::string& name)
{
  return std::string(URBANLENS_DATA_DIR) + "/" + name;
}

std::string TempPath(const std::string& name)
{
  return std::string(URBANLENS_TEMP_DIR) + "/TestCitySession_" + name;
}

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Counts one event of one object, and keeps the texts it carried.
struct Counter
{
  int Count = 0;
  std::vector<std::string> Texts;
  vtkNew<vtkCallbackCommand> Command;
  Counter(vtkObject* object, unsigned long event)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void* call) {
      auto* c = static_cast<Counter*>(self);
      ++c->Count;
      if (call)
        c->Texts.emplace_back(static_cast<const char*>(call));
    });
    object->AddObserver(event, this->Command);
  }
};

// The progress stages, in the order they reported.
struct Stages
{
  vtkCitySession* Session;
  std::vector<std::string> Seen;
  vtkNew<vtkCallbackCommand> Command;
  explicit Stages(vtkCitySession* session)
    : Session(session)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      auto* s = static_cast<Stages*>(self);
      const std::string stage = s->Session->GetProgressText() ? s->Session->GetProgressText() : "";
      if (s->Seen.empty() || s->Seen.back() != stage)
        s->Seen.push_back(stage);
    });
    session->AddObserver(vtkCommand::ProgressEvent, this->Command);
  }
};

// What reaches VTK's output window.
class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override { this->Texts.emplace_back(text ? text : ""); }
  std::vector<std::string> Texts;
};
vtkStandardNewMacro(CapturingOutputWindow);

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
}

TEST(CitySession, OpensCityGMLWithTheCityGMLReader)
{
  vtkNew<vtkCitySession> session;
  session->SetFileName(DataFile("CityGML_v2.gml").c_str());
  ASSERT_TRUE(session->Open());
  ASSERT_NE(session->GetReader(), nullptr);
  EXPECT_STREQ(session->GetReader()->GetClassName(), "vtkCityGMLBuildingReader");
  EXPECT_GT(session->GetReader()->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(session->GetNumberOfBuildings(), 1);
  EXPECT_EQ(session->GetBuildingId(0), "DEBY_LOD2_5744682");
  EXPECT_TRUE(session->GetErrorMessages().empty());
}

TEST(CitySession, OpensCityJSONByExtensionAndByContent)
{
  // The set of CityJSON "Building" objects, read from the text by a regex
  // (the reader parses it with its own JSON parser).
  const std::string text = Slurp(DataFile("multi_lod.json"));
  std::set<std::string> expected;
  const std::regex building("\"([^\"]+)\"\\s*:\\s*\\{\\s*\"type\"\\s*:\\s*\"Building\"");
  for (auto m = std::sregex_iterator(text.begin(), text.end(), building);
       m != std::sregex_iterator(); ++m)
    expected.insert((*m)[1]);
  ASSERT_FALSE(expected.empty()) << "the oracle found the buildings";

  // The same bytes under a name that says nothing: the content decides.
  const std::string renamed = TempPath("multi_lod.model");
  std::ofstream(renamed, std::ios::binary) << text;
  for (const std::string& file : { DataFile("multi_lod.json"), renamed })
  {
    SCOPED_TRACE(file);
    vtkNew<vtkCitySession> session;
    session->SetFileName(file.c_str());
    ASSERT_TRUE(session->Open());
    EXPECT_TRUE(vtkCityJSONBuildingReader::SafeDownCast(session->GetReader()));
    std::set<std::string> read;
    for (vtkIdType b = 0; b < session->GetNumberOfBuildings(); ++b)
      read.insert(session->GetBuildingId(b));
    EXPECT_EQ(read, expected);
  }
}

TEST(CitySession, MissingFileAndDirectoryAreRefusedNamingThem)
{
  const std::string missing = DataFile("no_such_model.gml");
  const std::string folder = TempPath("a_folder.gml");
  ::mkdir(folder.c_str(), 0755);
  for (const std::string& file : { missing, folder })
  {
    SCOPED_TRACE(file);
    vtkNew<vtkCitySession> session;
    Counter errors(session, vtkCommand::ErrorEvent);
    session->SetFileName(file.c_str());
    EXPECT_FALSE(session->Open());
    // Refused by type before a reader opens it (a FIFO would block one).
    EXPECT_EQ(session->GetReader(), nullptr);
    ASSERT_EQ(session->GetErrorMessages().size(), 1u);
    const std::string& message = session->GetErrorMessages()[0];
    EXPECT_TRUE(Contains(message, file)) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    EXPECT_EQ(errors.Count, 1) << "passed on to the session's observers";
    EXPECT_EQ(session->GetNumberOfBuildings(), 0);
    EXPECT_EQ(session->GetFacades(), nullptr);
  }
}

TEST(CitySession, BrokenFileFailsWithTheReadersErrorNamingIt)
{
  const std::string file = TempPath("empty.gml");
  std::ofstream(file, std::ios::binary).flush();
  vtkNew<vtkCitySession> session;
  session->SetFileName(file.c_str());
  session->KeepGoingOn(); // nothing read fails even so
  EXPECT_FALSE(session->Open());
  ASSERT_NE(session->GetReader(), nullptr) << "a regular file reaches the reader";
  ASSERT_FALSE(session->GetErrorMessages().empty());
  EXPECT_TRUE(Contains(session->GetErrorMessages()[0], file)) << session->GetErrorMessages()[0];
  EXPECT_EQ(session->GetFacades(), nullptr);
}

TEST(CitySession, ErrorsFailUnlessKeepGoing)
{
  // Polygons the reader skips with an error; the rest of the file is read.
  const std::string file = std::string(URBANLENS_TEST_DATA_DIR) + "/bad/bad_polygons.gml";
  vtkNew<vtkCitySession> strict;
  strict->SetFileName(file.c_str());
  EXPECT_FALSE(strict->Open());
  ASSERT_FALSE(strict->GetErrorMessages().empty());
  EXPECT_GT(strict->GetReader()->GetOutput()->GetNumberOfCells(), 0) << "what the case needs";

  vtkNew<vtkCitySession> lenient;
  lenient->SetFileName(file.c_str());
  lenient->KeepGoingOn();
  EXPECT_TRUE(lenient->Open());
  EXPECT_EQ(lenient->GetErrorMessages(), strict->GetErrorMessages());
  EXPECT_GT(lenient->GetNumberOfBuildings(), 0);
  EXPECT_NE(lenient->GetFacades(), nullptr);
}

TEST(CitySession, LoDReachesTheReader)
{
  auto lodsOf = [](vtkCitySession* session) {
    std::set<int> lods;
    vtkDataArray* lod = session->GetReader()->GetOutput()->GetCellData()->GetArray("LOD");
    for (vtkIdType c = 0; lod && c < lod->GetNumberOfTuples(); ++c)
      lods.insert(static_cast<int>(lod->GetTuple1(c)));
    return lods;
  };
  vtkNew<vtkCitySession> highest;
  highest->SetFileName(DataFile("multi_lod.json").c_str());
  ASSERT_TRUE(highest->Open());
  EXPECT_EQ(lodsOf(highest), std::set<int>{ 2 });
  vtkNew<vtkCitySession> one;
  one->SetFileName(DataFile("multi_lod.json").c_str());
  one->SetLOD(1);
  ASSERT_TRUE(one->Open());
  EXPECT_EQ(lodsOf(one), std::set<int>{ 1 });
}

TEST(CitySession, ReadTexturesReachesTheReader)
{
  // The DEB file's walls carry photographs: texture coordinates when read.
  const std::string file = DataFile("DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml");
  vtkNew<vtkCitySession> session;
  session->SetFileName(file.c_str());
  EXPECT_TRUE(session->GetReadTextures()) << "the reader's default";
  ASSERT_TRUE(session->Open());
  EXPECT_NE(session->GetReader()->GetOutput()->GetPointData()->GetTCoords(), nullptr);
  session->ReadTexturesOff();
  ASSERT_TRUE(session->Open());
  EXPECT_FALSE(session->GetReader()->GetReadTextures());
  EXPECT_EQ(session->GetReader()->GetOutput()->GetPointData()->GetTCoords(), nullptr);
}

TEST(CitySession, CRSOverrideReachesTheReader)
{
  vtkNew<vtkCitySession> session;
  session->SetFileName(DataFile("Building_LOD2-EPSG25832.gml").c_str());
  ASSERT_TRUE(session->Open());
  EXPECT_EQ(session->GetReader()->GetCRS()->GetEPSG(), 25832) << "the file's own";
  session->SetSrsNameOverride("EPSG:25833");
  ASSERT_TRUE(session->Open());
  EXPECT_EQ(session->GetReader()->GetCRS()->GetEPSG(), 25833);
}

TEST(CitySession, BuildingIndexFollowsTheFileOrder)
{
  // The buildings in the order their elements stand in the file.
  const std::string text = Slurp(DataFile("berlin_open_data_sample_data.citygml"));
  std::vector<std::string> expected;
  const std::regex building("<bldg:Building gml:id=\"([^\"]+)\"");
  for (auto m = std::sregex_iterator(text.begin(), text.end(), building);
       m != std::sregex_iterator(); ++m)
    expected.push_back((*m)[1]);
  ASSERT_GT(expected.size(), 10u);

  vtkNew<vtkCitySession> session;
  session->SetFileName(DataFile("berlin_open_data_sample_data.citygml").c_str());
  ASSERT_TRUE(session->Open());
  ASSERT_EQ(session->GetNumberOfBuildings(), static_cast<vtkIdType>(expected.size()));
  for (std::size_t b = 0; b < expected.size(); ++b)
  {
    EXPECT_EQ(session->GetBuildingId(static_cast<vtkIdType>(b)), expected[b]);
    EXPECT_EQ(session->FindBuilding(expected[b]), static_cast<vtkIdType>(b));
  }
  EXPECT_EQ(session->FindBuilding("BLDG_NOT_IN_THE_FILE"), -1);
  EXPECT_EQ(session->GetBuildingId(-1), "");
  EXPECT_EQ(session->GetBuildingId(session->GetNumberOfBuildings()), "");
}

TEST(CitySession, BuildingSelectionWithNeighbourhood)
{
  const std::string file = DataFile("berlin_open_data_sample_data.citygml");
  const std::string id = "BLDG_0003000e002837ee";
  vtkNew<vtkCitySession> alone;
  alone->SetFileName(file.c_str());
  alone->SetBuildingId(id.c_str());
  ASSERT_TRUE(alone->Open());
  ASSERT_EQ(alone->GetNumberOfBuildings(), 1);
  EXPECT_EQ(alone->GetBuildingId(0), id);

  vtkNew<vtkCitySession> near;
  near->SetFileName(file.c_str());
  near->SetBuildingId(id.c_str());
  near->SetNeighbourhoodRadius(30.0);
  ASSERT_TRUE(near->Open());
  EXPECT_GT(near->GetNumberOfBuildings(), 1) << "its neighbours too";
  EXPECT_GE(near->FindBuilding(id), 0);

  vtkNew<vtkCitySession> all;
  all->SetFileName(file.c_str());
  ASSERT_TRUE(all->Open());
  EXPECT_GT(all->GetNumberOfBuildings(), near->GetNumberOfBuildings()) << "not the whole file";
}

TEST(CitySession, FacadesAreMadeOnceAndKept)
{
  vtkNew<vtkCitySession> session;
  session->SetFileName(DataFile("berlin_open_data_sample_data.citygml").c_str());
  ASSERT_TRUE(session->Open());
  vtkSmartPointer<vtkFacadeExtractor> facades = session->GetFacades();
  ASSERT_NE(facades, nullptr);
  Counter runs(facades, vtkCommand::StartEvent);
  const vtkMTimeType made = facades->GetFacadeTable()->GetMTime();
  EXPECT_EQ(session->GetFacades(), facades.Get());
  EXPECT_EQ(runs.Count, 0) << "the second request runs nothing";
  EXPECT_EQ(facades->GetFacadeTable()->GetMTime(), made);

  // Each building's rows, once.
  vtkTable* buildings = facades->GetBuildingTable();
  vtkIdType rows = 0;
  for (vtkIdType b = 0; b < session->GetNumberOfBuildings(); ++b)
  {
    vtkTable* mine = session->GetBuildingFacades(b);
    ASSERT_NE(mine, nullptr);
    EXPECT_EQ(session->GetBuildingFacades(b), mine);
    EXPECT_EQ(mine->GetNumberOfRows(), buildings->GetValueByName(b, "Facades").ToInt());
    vtkDataArray* index = vtkDataArray::SafeDownCast(mine->GetColumnByName("BuildingIndex"));
    ASSERT_NE(index, nullptr);
    for (vtkIdType r = 0; r < mine->GetNumberOfRows(); ++r)
      EXPECT_EQ(static_cast<vtkIdType>(index->GetTuple1(r)), b);
    EXPECT_EQ(mine->GetNumberOfColumns(), facades->GetFacadeTable()->GetNumberOfColumns());
    rows += mine->GetNumberOfRows();
  }
  EXPECT_EQ(rows, facades->GetFacadeTable()->GetNumberOfRows());
  EXPECT_EQ(session->GetBuildingFacades(-1), nullptr);
  EXPECT_EQ(session->GetBuildingFacades(session->GetNumberOfBuildings()), nullptr);
  EXPECT_EQ(runs.Count, 0);

  // A new Open() starts over (the old extractor is held here, so its
  // address cannot come back for the new one).
  ASSERT_TRUE(session->Open());
  EXPECT_NE(session->GetFacades(), facades.Get());
}

TEST(CitySession, RigsArePerBuildingMadeOnceAndFollowTheirSettings)
{
  vtkNew<vtkCitySession> session;
  session->SetFileName(DataFile("berlin_open_data_sample_data.citygml").c_str());
  ASSERT_TRUE(session->Open());
  const vtkIdType b = session->FindBuilding("BLDG_0003000e002837ee");
  ASSERT_GE(b, 0);
  session->GetCameraRigSettings()->SetMaximumSize(1024);
  vtkMCOPCameraRig* rig = session->GetCameraRig(b);
  ASSERT_NE(rig, nullptr);
  EXPECT_EQ(rig->GetBuildingIndex(), b);
  // One camera per façade of that building (no generalization), each on one of its rows.
  vtkTable* mine = session->GetBuildingFacades(b);
  EXPECT_EQ(rig->GetOutput()->GetNumberOfRows(), mine->GetNumberOfRows());
  vtkDataArray* cameraBuilding =
    vtkDataArray::SafeDownCast(rig->GetOutput()->GetColumnByName("BuildingIndex"));
  ASSERT_NE(cameraBuilding, nullptr);
  for (vtkIdType c = 0; c < cameraBuilding->GetNumberOfTuples(); ++c)
    EXPECT_EQ(static_cast<vtkIdType>(cameraBuilding->GetTuple1(c)), b);
  auto widthOf = [](vtkMCOPCameraRig* r) {
    vtkDataArray* size = r->GetOutput()->GetFieldData()->GetArray("PanoramaSize");
    return size ? std::max(size->GetComponent(0, 0), size->GetComponent(0, 1)) : -1.0;
  };
  EXPECT_EQ(widthOf(rig), 1024.0) << "the settings reached it";

  Counter runs(rig, vtkCommand::StartEvent);
  EXPECT_EQ(session->GetCameraRig(b), rig);
  EXPECT_EQ(runs.Count, 0) << "the second request runs nothing";

  // Another building: another rig; the first stays as it was.
  const vtkIdType other = b == 0 ? 1 : 0;
  vtkMCOPCameraRig* second = session->GetCameraRig(other);
  ASSERT_NE(second, nullptr);
  EXPECT_NE(second, rig);
  EXPECT_EQ(second->GetBuildingIndex(), other);
  EXPECT_EQ(runs.Count, 0);

  // A changed setting: the same rig, run once more.
  session->GetCameraRigSettings()->SetMaximumSize(512);
  EXPECT_EQ(session->GetCameraRig(b), rig);
  EXPECT_EQ(runs.Count, 1);
  EXPECT_EQ(widthOf(rig), 512.0);
  EXPECT_EQ(session->GetCameraRig(-1), nullptr);
  EXPECT_EQ(session->GetCameraRig(session->GetNumberOfBuildings()), nullptr);
}

TEST(CitySession, WarningsGoToObserversElseTheOutputWindow)
{
  // A CityJSON file without a CRS: read, with a warning saying so.
  const std::string file = DataFile("multi_lod.json");
  vtkNew<vtkCitySession> observed;
  Counter warnings(observed, vtkCommand::WarningEvent);
  observed->SetFileName(file.c_str());
  ASSERT_TRUE(observed->Open());
  ASSERT_EQ(observed->GetWarningMessages().size(), 1u);
  EXPECT_TRUE(Contains(observed->GetWarningMessages()[0], "coordinate reference system"));
  ASSERT_EQ(warnings.Count, 1);
  EXPECT_TRUE(Contains(warnings.Texts[0], observed->GetWarningMessages()[0]));

  vtkNew<CapturingOutputWindow> window;
  vtkOutputWindow* before = vtkOutputWindow::GetInstance();
  before->Register(nullptr);
  vtkOutputWindow::SetInstance(window);
  vtkNew<vtkCitySession> unobserved;
  unobserved->SetFileName(file.c_str());
  const bool opened = unobserved->Open();
  vtkOutputWindow::SetInstance(before);
  before->UnRegister(nullptr);
  ASSERT_TRUE(opened);
  ASSERT_EQ(unobserved->GetWarningMessages(), observed->GetWarningMessages());
  ASSERT_EQ(window->Texts.size(), 1u) << "shown once, as the reader would have";
  EXPECT_TRUE(Contains(window->Texts[0], unobserved->GetWarningMessages()[0]));
}

TEST(CitySession, ProgressNamesItsStage)
{
  vtkNew<vtkCitySession> session;
  Stages stages(session);
  session->SetFileName(DataFile("berlin_open_data_sample_data.citygml").c_str());
  ASSERT_TRUE(session->Open());
  ASSERT_NE(session->GetFacades(), nullptr);
  EXPECT_EQ(stages.Seen, (std::vector<std::string>{ "read", "facades" }));
}

namespace
{
// The progress of one stage ("read", "facades"), and a Cancel() at the
// `cancelAt`-th report of it with a value above 0 (0: never).
struct ProgressLog
{
  vtkCitySession* Session;
  std::string Stage;
  int CancelAt;
  std::vector<double> Values;
  vtkNew<vtkCallbackCommand> Command;
  ProgressLog(vtkCitySession* session, const std::string& stage, int cancelAt)
    : Session(session)
    , Stage(stage)
    , CancelAt(cancelAt)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void* call) {
      auto* log = static_cast<ProgressLog*>(self);
      const char* stage = log->Session->GetProgressText();
      if (!stage || log->Stage != stage)
        return;
      const double value = *static_cast<double*>(call);
      log->Values.push_back(value);
      const auto above =
        std::count_if(log->Values.begin(), log->Values.end(), [](double v) { return v > 0.0; });
      if (log->CancelAt > 0 && value > 0.0 && above == log->CancelAt)
        log->Session->Cancel();
    });
    session->AddObserver(vtkCommand::ProgressEvent, this->Command);
  }
  // Values strictly between the stage's start and the end of its parsing.
  std::size_t During(double end) const
  {
    std::set<double> inside;
    for (double v : this->Values)
      if (v > 0.0 && v < end)
        inside.insert(v);
    return inside.size();
  }
};
}

// The readers report while they parse, not only at the end: CityGML per
// 256 KiB block (Potsdam: 1.4 MB), CityJSON when the text is read,
// parsed and per 64 objects converted (Delft: 1.4 MB), and the stages after.
TEST(CitySession, TheReadReportsProgressWhileParsing)
{
  for (const char* name : { "Potsdam_LoD1.gml", "delft.json" })
  {
    vtkNew<vtkCitySession> session;
    ProgressLog log(session, "read", 0);
    session->SetFileName(DataFile(name).c_str());
    session->KeepGoingOn();
    ASSERT_TRUE(session->Open()) << name;
    EXPECT_GE(log.During(0.8), 3u) << name << ": values while parsing";
    EXPECT_GE(log.During(1.0) - log.During(0.8), 3u) << name << ": values after parsing";
    ASSERT_FALSE(log.Values.empty());
    EXPECT_EQ(log.Values.back(), 1.0) << name;
    EXPECT_TRUE(std::is_sorted(log.Values.begin(), log.Values.end())) << name;
  }
}

// Cancel() from a ProgressEvent observer stops the read at the reader's
// next check: Open() fails with no error message, the progress stops where
// it was, and the next Open() reads the whole file again. A cancelled
// façade extraction gives null and runs again when asked again.
TEST(CitySession, CancelStopsTheReadAndTheFacadesWithoutAnError)
{
  for (const char* name : { "berlin_open_data_sample_data.citygml", "delft.json" })
  {
    vtkNew<vtkCitySession> session;
    session->SetFileName(DataFile(name).c_str());
    session->KeepGoingOn();
    Counter quiet(session, vtkCommand::WarningEvent); // Delft's footprint warnings
    {
      ProgressLog log(session, "read", 1);
      EXPECT_FALSE(session->Open()) << name;
      EXPECT_TRUE(session->GetCancelled()) << name;
      EXPECT_TRUE(session->GetErrorMessages().empty())
        << name << ": " << session->GetErrorMessages().front();
      ASSERT_FALSE(log.Values.empty());
      EXPECT_LT(*std::max_element(log.Values.begin(), log.Values.end()), 0.6)
        << name << ": the read went on after the cancel";
      EXPECT_EQ(session->GetNumberOfBuildings(), 0) << name;
      EXPECT_EQ(session->GetFacades(), nullptr) << name;
      session->RemoveObserver(log.Command);
    }
    ASSERT_TRUE(session->Open()) << name;
    EXPECT_FALSE(session->GetCancelled()) << name;
    EXPECT_GT(session->GetNumberOfBuildings(), 10) << name;
    {
      ProgressLog log(session, "facades", 1);
      EXPECT_EQ(session->GetFacades(), nullptr) << name;
      EXPECT_TRUE(session->GetCancelled()) << name;
      session->RemoveObserver(log.Command);
    }
    ASSERT_NE(session->GetFacades(), nullptr) << name;
    EXPECT_FALSE(session->GetCancelled()) << name;
    EXPECT_EQ(
      session->GetFacades()->GetBuildingTable()->GetNumberOfRows(), session->GetNumberOfBuildings())
      << name;
  }
}

TEST(CitySession, PrintSelfShowsEverySetting)
{
  vtkNew<vtkCitySession> session;
  session->SetFileName("city.gml");
  session->SetLOD(3);
  session->SetSrsNameOverride("EPSG:25833");
  session->SetBuildingId("B1");
  session->SetNeighbourhoodRadius(12.5);
  session->KeepGoingOn();
  session->GetCameraRigSettings()->SetMaximumSize(777);
  session->GetCameraRigSettings()->SetLayoutToStrip();
  session->GetCameraRigSettings()->SetTargetAspect(2.5);
  session->GetCameraRigSettings()->SetRowGap(9);
  session->GetCameraRigSettings()->SetGeneralizeTolerance(0.75);
  session->GetCameraRigSettings()->SetNearDistance(2.25);
  session->GetCameraRigSettings()->SetFarDistance(40);
  std::ostringstream os;
  session->Print(os);
  for (const char* line : { "FileName: city.gml", "LOD: 3", "SrsNameOverride: EPSG:25833",
         "BuildingId: B1", "NeighbourhoodRadius: 12.5", "KeepGoing: On", "MaximumSize 777",
         "Layout Strip", "TargetAspect 2.5", "RowGap 9", "GeneralizeTolerance 0.75",
         "NearDistance 2.25", "FarDistance 40" })
    EXPECT_TRUE(Contains(os.str(), line)) << line << " in\n" << os.str();
}
