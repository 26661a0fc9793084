// SPDX-License-Identifier: BSD-3-Clause
#include "ObjectController.h"

#include "AppCells.h"
#include "AppView.h"
#include "IdentifyPanel.h"

#include "vtkCellData.h"
#include "vtkCityObjectInfo.h"
#include "vtkDataArray.h"
#include "vtkPanoramaAppearance.h"
#include "vtkProperty.h"
#include "vtkStringArray.h"

#include <QDockWidget>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>

#include <vector>

ObjectController::ObjectController(AppView& view, QObject* parent)
  : QObject(parent)
  , V(view)
{
  // The selected object's surfaces drawn over the building in a highlight colour.
  this->HighlightActor->SetMapper(this->HighlightMapper);
  this->HighlightMapper->ScalarVisibilityOff();
  this->HighlightMapper->SetResolveCoincidentTopologyToPolygonOffset();
  this->HighlightMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2, -2);
  this->HighlightActor->GetProperty()->SetColor(1.0, 0.8, 0.0);
  this->HighlightActor->GetProperty()->SetLighting(false);
  this->HighlightActor->PickableOff();
  this->HighlightActor->SetVisibility(false);
}

ObjectController::~ObjectController() = default;

void ObjectController::Attach(QTreeWidget* tree, IdentifyPanel* panel)
{
  this->Tree = tree;
  this->Panel = panel;
  this->V.DetailRenderer->AddActor(this->HighlightActor);
}

void ObjectController::ShowBuilding(vtkSmartPointer<vtkPolyData> triangles)
{
  this->All = triangles;
  this->Hidden.clear();
  this->Isolated.clear();
  this->FillTree();
}

void ObjectController::FillTree()
{
  const QSignalBlocker block(this->Tree);
  this->Tree->clear();
  this->HighlightActor->SetVisibility(false);
  if (!this->Objects->Build(this->V.Reader->GetOutput(), this->V.Building))
    return;
  const auto& nodes = this->Objects->GetNodes();
  std::vector<QTreeWidgetItem*> items(nodes.size(), nullptr);
  // Parents come before their children except openings, which may name a
  // later wall: two passes.
  std::vector<int> order;
  for (int n = 0; n < static_cast<int>(nodes.size()); ++n)
    if (nodes[n].Kind != vtkCityObjectTree::Opening)
      order.push_back(n);
  for (int n = 0; n < static_cast<int>(nodes.size()); ++n)
    if (nodes[n].Kind == vtkCityObjectTree::Opening)
      order.push_back(n);
  for (int n : order)
  {
    const auto& node = nodes[n];
    const QString id = QString::fromStdString(node.Id);
    const QString label = node.Kind == vtkCityObjectTree::Building ? "Building " + id
      : node.Kind == vtkCityObjectTree::Part                       ? "Part " + id
                                             : QString::fromStdString(node.Type) + " " + id;
    QTreeWidgetItem* item =
      node.Parent < 0 ? new QTreeWidgetItem(this->Tree) : new QTreeWidgetItem(items[node.Parent]);
    item->setText(0, label);
    item->setData(0, Qt::UserRole, n);
    items[n] = item;
  }
  this->Tree->expandToDepth(1);
}

bool ObjectController::SelectObject(int node)
{
  const auto& nodes = this->Objects->GetNodes();
  if (node < 0 || node >= static_cast<int>(nodes.size()) || !this->All)
  {
    this->HighlightActor->SetVisibility(false);
    return false;
  }
  const auto ids = this->Objects->GetSurfaceIds(node);
  const std::set<std::string> lit(ids.begin(), ids.end());
  this->HighlightMapper->SetInputData(AppCells::SurfacesWhere(this->V.Triangulator->GetOutput(),
    this->V.Building, [&lit](const std::string& id) { return lit.count(id) > 0; }));
  this->HighlightActor->SetVisibility(true);
  // The tree shows the selection too (when called from elsewhere).
  for (QTreeWidgetItemIterator it(this->Tree); *it; ++it)
    if ((*it)->data(0, Qt::UserRole).toInt() == node && this->Tree->currentItem() != *it)
    {
      const QSignalBlocker block(this->Tree);
      this->Tree->setCurrentItem(*it);
    }
  vtkCityObjectInfo::Surface surface;
  const auto& n = nodes[static_cast<std::size_t>(node)];
  vtkPolyData* model = this->V.Reader->GetOutput();
  if ((n.Kind == vtkCityObjectTree::Surface || n.Kind == vtkCityObjectTree::Opening) &&
    vtkCityObjectInfo::DescribeSurface(model, this->V.Building, n.Id, surface))
    this->Panel->ShowSurface(surface,
      vtkCityObjectInfo::GetBuildingAttributes(model->GetFieldData(), this->V.Building),
      "(selected in Objects)");
  else
    this->Panel->ClearSurface();
  this->V.DetailWindow->Render();
  return true;
}

void ObjectController::HideObject(int node)
{
  const auto ids = this->Objects->GetSurfaceIds(node);
  this->Hidden.insert(ids.begin(), ids.end());
  this->ApplyVisibility();
}

void ObjectController::IsolateObject(int node)
{
  const auto ids = this->Objects->GetSurfaceIds(node);
  if (ids.empty())
    return;
  this->Isolated = { ids.begin(), ids.end() };
  this->ApplyVisibility();
}

void ObjectController::ShowAllObjects()
{
  this->Hidden.clear();
  this->Isolated.clear();
  this->ApplyVisibility();
}

void ObjectController::ApplyVisibility()
{
  if (!this->All)
    return;
  vtkSmartPointer<vtkPolyData> shown = this->All;
  if (this->IsFiltered())
  {
    shown = AppCells::SurfacesWhere(
      this->V.Triangulator->GetOutput(), this->V.Building, [this](const std::string& id) {
        return (this->Isolated.empty() || this->Isolated.count(id)) && !this->Hidden.count(id);
      });
    shown->GetCellData()->AddArray(vtkPanoramaAppearance::NewAppearanceColors(shown));
  }
  this->V.SelectedMapper->SetInputData(shown);
  // Isolated: the object alone, without the neighbours.
  this->V.NeighbourActor->SetVisibility(this->Isolated.empty());
  // Only the detail view's atlas depends on what is shown: the overview,
  // the legends and the atlas itself stay as they are.
  this->VisibilityChanged();
  this->V.DetailWindow->Render();
}

void ObjectController::Identify(const double p[3], int preferred)
{
  vtkPolyData* triangles = this->V.Where.GetTriangles();
  const vtkIdType cell = this->V.Where.SurfaceCellAt(p, preferred);
  auto* ids = triangles
    ? vtkStringArray::SafeDownCast(triangles->GetCellData()->GetAbstractArray("SurfaceId"))
    : nullptr;
  vtkDataArray* building =
    triangles ? triangles->GetCellData()->GetArray("BuildingIndex") : nullptr;
  vtkCityObjectInfo::Surface surface;
  vtkPolyData* model = this->V.Reader->GetOutput();
  if (cell < 0 || !ids || !building ||
    !vtkCityObjectInfo::DescribeSurface(
      model, static_cast<int>(building->GetTuple1(cell)), ids->GetValue(cell), surface))
  {
    this->Panel->ClearSurface();
    return;
  }
  if (auto* dock = qobject_cast<QDockWidget*>(this->Panel->parentWidget()))
    dock->raise();
  this->Panel->ShowSurface(surface,
    vtkCityObjectInfo::GetBuildingAttributes(model->GetFieldData(), surface.BuildingIndex),
    this->V.Where.Position(p));
}
