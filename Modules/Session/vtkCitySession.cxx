// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCitySession.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCityJSONBuildingReader.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFacadeExtractor.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMCOPCameraRig.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUrbanLensImageReader.h"
#include "vtkUrbanLensMessages.h"

#include <atomic>
#include <map>
#include <unordered_map>

vtkStandardNewMacro(vtkCitySession);

struct vtkCitySession::Internals
{
  vtkNew<vtkMCOPCameraRig> RigSettings;
  // Observes every part; taken off them when they are dropped, since a part
  // can outlive the session (the app keeps the reader it was given).
  vtkNew<vtkCallbackCommand> Relay;

  // Made by Open() and of what it read; dropped by the next Open().
  vtkSmartPointer<vtkCitySessionReader> Reader;
  bool Read = false;
  vtkSmartPointer<vtkFacadeExtractor> Facades;
  bool FacadesTried = false;
  std::map<vtkIdType, vtkSmartPointer<vtkTable>> BuildingFacades;
  std::map<vtkIdType, vtkSmartPointer<vtkMCOPCameraRig>> Rigs;
  std::unordered_map<std::string, vtkIdType> FirstIndexOf;
  bool Indexed = false;
  // Cancel() may come from another thread; the part's AbortExecute is set
  // on the thread running it, at its next progress report.
  std::atomic<bool> CancelRequested{ false };
  bool Cancelled = false;

  void Drop()
  {
    if (this->Reader)
      this->Reader->RemoveObserver(this->Relay);
    if (this->Facades)
      this->Facades->RemoveObserver(this->Relay);
    for (auto& rig : this->Rigs)
      rig.second->RemoveObserver(this->Relay);
    this->Reader = nullptr;
    this->Read = false;
    this->Facades = nullptr;
    this->FacadesTried = false;
    this->BuildingFacades.clear();
    this->Rigs.clear();
    this->FirstIndexOf.clear();
    this->Indexed = false;
  }
};

namespace
{
vtkStringArray* BuildingIdsOf(vtkCitySessionReader* reader)
{
  return reader ? vtkStringArray::SafeDownCast(
                    reader->GetOutput()->GetFieldData()->GetAbstractArray("BuildingIds"))
                : nullptr;
}
}

vtkCitySession::vtkCitySession()
  : Internal(new Internals)
{
  this->Internal->Relay->SetCallback(&vtkCitySession::Relay);
  this->Internal->Relay->SetClientData(this);
}

vtkCitySession::~vtkCitySession()
{
  this->Internal->Drop();
  delete this->Internal;
  this->SetFileName(nullptr);
  this->SetSrsNameOverride(nullptr);
  this->SetBuildingId(nullptr);
  this->SetProgressText(nullptr);
}

vtkMCOPCameraRig* vtkCitySession::GetCameraRigSettings()
{
  return this->Internal->RigSettings;
}

vtkCitySessionReader* vtkCitySession::GetReader()
{
  return this->Internal->Reader;
}

vtkCitySessionReader* vtkCitySession::NewReader(const char* fileName)
{
  return vtkCityJSONBuildingReader::NewReaderFor(fileName);
}

void vtkCitySession::Report(unsigned long event, const char* text)
{
  (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)
    .push_back(vtkUrbanLensMessages::MessageOf(text));
  // As vtkErrorMacro and vtkWarningMacro do: observers take it, else the output window.
  if (this->HasObserver(event))
    this->InvokeEvent(event, const_cast<char*>(text));
  else if (vtkObject::GetGlobalWarningDisplay())
  {
    if (event == vtkCommand::ErrorEvent)
      vtkOutputWindowDisplayErrorText(text);
    else
      vtkOutputWindowDisplayWarningText(text);
  }
}

void vtkCitySession::Relay(vtkObject* part, unsigned long event, void* clientData, void* callData)
{
  auto* self = static_cast<vtkCitySession*>(clientData);
  if (event == vtkCommand::ProgressEvent)
  {
    self->InvokeEvent(vtkCommand::ProgressEvent, callData); // an observer may Cancel() here
    if (self->Internal->CancelRequested)
      if (auto* algorithm = vtkAlgorithm::SafeDownCast(part))
        algorithm->AbortExecuteOn();
  }
  else
    self->Report(event, static_cast<const char*>(callData));
}

void vtkCitySession::Watch(vtkObject* part)
{
  for (unsigned long event :
    { vtkCommand::ErrorEvent, vtkCommand::WarningEvent, vtkCommand::ProgressEvent })
    part->AddObserver(event, this->Internal->Relay);
}

void vtkCitySession::Cancel()
{
  this->Internal->CancelRequested = true;
}

bool vtkCitySession::GetCancelled() const
{
  return this->Internal->Cancelled;
}

// Clears a cancel request before a part runs, and says after it whether it was cancelled.
void vtkCitySession::Begin()
{
  this->Internal->CancelRequested = false;
  this->Internal->Cancelled = false;
}

bool vtkCitySession::Aborted(vtkAlgorithm* part)
{
  this->Internal->Cancelled = part->GetAbortExecute() != 0;
  return this->Internal->Cancelled;
}

bool vtkCitySession::Open()
{
  Internals& in = *this->Internal;
  in.Drop();
  this->Begin();
  this->Errors.clear();
  this->Warnings.clear();
  this->Modified();
  if (!this->FileName || !*this->FileName)
  {
    this->Report(vtkCommand::ErrorEvent, "no file to open (FileName is empty)");
    return false;
  }
  std::string notRegular;
  if (!vtkUrbanLensImageReader::CheckRegularFile(this->FileName, notRegular))
  {
    this->Report(vtkCommand::ErrorEvent, notRegular.c_str());
    return false;
  }
  in.Reader.TakeReference(vtkCitySession::NewReader(this->FileName));
  this->Watch(in.Reader);
  in.Reader->SetFileName(this->FileName);
  in.Reader->SetLOD(this->LOD);
  in.Reader->SetReadTextures(this->ReadTextures);
  in.Reader->SetCellIdArrays(this->CellIdArrays);
  if (this->SrsNameOverride && *this->SrsNameOverride)
    in.Reader->SetSrsNameOverride(this->SrsNameOverride);
  if (this->BuildingId && *this->BuildingId)
  {
    in.Reader->AddBuildingId(this->BuildingId);
    in.Reader->SetNeighbourhoodRadius(this->NeighbourhoodRadius);
  }
  this->SetProgressText("read");
  in.Reader->Update();
  if (this->Aborted(in.Reader))
    return false;
  // A fatal error leaves no output; any error fails unless KeepGoing.
  const bool fatal = in.Reader->GetOutput()->GetNumberOfCells() == 0 && !this->Errors.empty();
  in.Read = !fatal && (this->KeepGoing || this->Errors.empty());
  return in.Read;
}

vtkIdType vtkCitySession::GetNumberOfBuildings()
{
  vtkStringArray* ids = this->Internal->Read ? BuildingIdsOf(this->Internal->Reader) : nullptr;
  return ids ? ids->GetNumberOfValues() : 0;
}

std::string vtkCitySession::GetBuildingId(vtkIdType index)
{
  if (index < 0 || index >= this->GetNumberOfBuildings())
    return std::string();
  return BuildingIdsOf(this->Internal->Reader)->GetValue(index);
}

vtkIdType vtkCitySession::FindBuilding(const std::string& id)
{
  Internals& in = *this->Internal;
  if (!in.Indexed)
  {
    in.Indexed = true;
    const vtkIdType n = this->GetNumberOfBuildings();
    vtkStringArray* ids = BuildingIdsOf(in.Reader);
    in.FirstIndexOf.reserve(static_cast<std::size_t>(n));
    for (vtkIdType b = 0; b < n; ++b)
      in.FirstIndexOf.emplace(ids->GetValue(b), b); // a repeated id keeps its first index
  }
  const auto found = in.FirstIndexOf.find(id);
  return found == in.FirstIndexOf.end() ? -1 : found->second;
}

vtkFacadeExtractor* vtkCitySession::GetFacades()
{
  Internals& in = *this->Internal;
  if (!in.Read)
    return nullptr;
  if (!in.FacadesTried)
  {
    in.FacadesTried = true;
    this->Begin();
    const std::size_t errorsBefore = this->Errors.size();
    vtkNew<vtkFacadeExtractor> extractor;
    this->Watch(extractor);
    extractor->SetInputConnection(in.Reader->GetOutputPort());
    this->SetProgressText("facades");
    extractor->Update();
    if (this->Aborted(extractor))
    {
      extractor->RemoveObserver(in.Relay);
      in.FacadesTried = false; // made again when asked again
      return nullptr;
    }
    if (this->KeepGoing || this->Errors.size() == errorsBefore)
      in.Facades = extractor;
    else
      extractor->RemoveObserver(in.Relay);
  }
  return in.Facades;
}

vtkTable* vtkCitySession::GetBuildingFacades(vtkIdType index)
{
  Internals& in = *this->Internal;
  vtkFacadeExtractor* facades = this->GetFacades();
  if (!facades || index < 0 || index >= this->GetNumberOfBuildings())
    return nullptr;
  vtkSmartPointer<vtkTable>& rows = in.BuildingFacades[index];
  if (!rows)
  {
    vtkTable* all = facades->GetFacadeTable();
    vtkDataArray* building = vtkDataArray::SafeDownCast(all->GetColumnByName("BuildingIndex"));
    vtkNew<vtkIdList> mine;
    for (vtkIdType r = 0; building && r < all->GetNumberOfRows(); ++r)
      if (static_cast<vtkIdType>(building->GetTuple1(r)) == index)
        mine->InsertNextId(r);
    rows = vtkSmartPointer<vtkTable>::New();
    for (vtkIdType c = 0; c < all->GetNumberOfColumns(); ++c)
    {
      vtkAbstractArray* column = all->GetColumn(c);
      vtkSmartPointer<vtkAbstractArray> part;
      part.TakeReference(column->NewInstance());
      part->SetName(column->GetName());
      part->SetNumberOfComponents(column->GetNumberOfComponents());
      part->SetNumberOfTuples(mine->GetNumberOfIds()); // GetTuples fills, it does not allocate
      column->GetTuples(mine, part);
      rows->AddColumn(part);
    }
    rows->GetFieldData()->ShallowCopy(all->GetFieldData());
  }
  return rows;
}

vtkMCOPCameraRig* vtkCitySession::GetCameraRig(vtkIdType index)
{
  Internals& in = *this->Internal;
  vtkFacadeExtractor* facades = this->GetFacades();
  if (!facades || index < 0 || index >= this->GetNumberOfBuildings() ||
    facades->GetBuildingTable()->GetValueByName(index, "Facades").ToInt() == 0)
    return nullptr;
  vtkSmartPointer<vtkMCOPCameraRig>& rig = in.Rigs[index];
  if (!rig)
  {
    rig = vtkSmartPointer<vtkMCOPCameraRig>::New();
    this->Watch(rig);
    rig->SetInputConnection(facades->GetOutputPort(1));
    rig->SetBuildingIndex(static_cast<int>(index));
  }
  // Unchanged settings leave the rig as it is (VTK's setters modify on change only).
  vtkMCOPCameraRig* s = in.RigSettings;
  rig->SetMaximumSize(s->GetMaximumSize());
  rig->SetLayout(s->GetLayout());
  rig->SetTargetAspect(s->GetTargetAspect());
  rig->SetRowGap(s->GetRowGap());
  rig->SetGeneralizeTolerance(s->GetGeneralizeTolerance());
  rig->SetNearDistance(s->GetNearDistance());
  rig->SetFarDistance(s->GetFarDistance());
  this->SetProgressText("rig");
  this->Begin();
  rig->Update();
  if (this->Aborted(rig))
  {
    rig->Modified(); // runs again when asked again
    return nullptr;
  }
  return rig;
}

void vtkCitySession::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto text = [](const char* s) { return s && *s ? s : "(none)"; };
  os << indent << "FileName: " << text(this->FileName) << "\n";
  os << indent << "LOD: " << this->LOD << (this->LOD < 0 ? " (highest)" : "") << "\n";
  os << indent << "SrsNameOverride: " << text(this->SrsNameOverride) << "\n";
  os << indent << "BuildingId: " << text(this->BuildingId) << "\n";
  os << indent << "NeighbourhoodRadius: " << this->NeighbourhoodRadius << "\n";
  os << indent << "KeepGoing: " << (this->KeepGoing ? "On" : "Off") << "\n";
  os << indent << "ReadTextures: " << (this->ReadTextures ? "On" : "Off") << "\n";
  os << indent << "CellIdArrays: " << (this->CellIdArrays ? "On" : "Off") << "\n";
  vtkMCOPCameraRig* s = this->Internal->RigSettings;
  os << indent << "CameraRigSettings: MaximumSize " << s->GetMaximumSize() << ", Layout "
     << (s->GetLayout() == vtkMCOPCameraRig::Strip ? "Strip" : "Rows") << ", TargetAspect "
     << s->GetTargetAspect() << ", RowGap " << s->GetRowGap() << ", GeneralizeTolerance "
     << s->GetGeneralizeTolerance() << ", NearDistance " << s->GetNearDistance() << ", FarDistance "
     << s->GetFarDistance() << "\n";
  const Internals& in = *this->Internal;
  os << indent << "Reader: " << (in.Reader ? in.Reader->GetClassName() : "(none)")
     << (in.Read ? ", read" : "") << "\n";
  os << indent << "Facades: " << (in.Facades ? "extracted" : "(not extracted)") << "\n";
  os << indent << "Cached: " << in.BuildingFacades.size() << " façade tables, " << in.Rigs.size()
     << " rigs\n";
  os << indent << "Messages: " << this->Errors.size() << " errors, " << this->Warnings.size()
     << " warnings\n";
  os << indent << "Cancelled: " << (in.Cancelled ? "yes" : "no") << "\n";
}
