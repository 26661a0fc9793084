// SPDX-License-Identifier: BSD-3-Clause
// The Objects panel and Identify: the shown building's tree (building ›
// parts › surfaces › openings, vtkCityObjectTree) with select, hide and
// isolate in the detail view, and the surface under a point described in
// the Identify panel. Works on an AppView; the window gives it the tree
// widget and the panel.
#ifndef ObjectController_h
#define ObjectController_h

#include "vtkActor.h"
#include "vtkCityObjectTree.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkSmartPointer.h"

#include <QObject>

#include <functional>
#include <set>
#include <string>

struct AppView;
class IdentifyPanel;
class QTreeWidget;

class ObjectController : public QObject
{
  Q_OBJECT
public:
  ObjectController(AppView& view, QObject* parent = nullptr);
  ~ObjectController() override;
  /** Puts the highlight into the detail view (where the actors' order wants it) and fills `tree`.
   */
  void Attach(QTreeWidget* tree, IdentifyPanel* panel);
  /** After hide, isolate or show all changed what the detail view draws (photographs, atlas,
   * see-through). */
  std::function<void()> VisibilityChanged = []() {};

  /** The building shown now (the view's Building): its triangles and its tree again. */
  void ShowBuilding(vtkSmartPointer<vtkPolyData> triangles);
  bool SelectObject(int node);
  void HideObject(int node);
  void IsolateObject(int node);
  void ShowAllObjects();
  /** Whether some surfaces are hidden or isolated. */
  bool IsFiltered() const { return !this->Hidden.empty() || !this->Isolated.empty(); }
  bool IsIsolated() const { return !this->Isolated.empty(); }

  /**
   * Shows the surface under local point p in the Identify panel (cleared
   * where none); where surfaces coincide there, one of building `preferred`'s.
   */
  void Identify(const double p[3], int preferred = -1);

  vtkCityObjectTree* GetObjects() { return this->Objects; }
  vtkActor* GetHighlightActor() { return this->HighlightActor; }

private:
  void FillTree();
  void ApplyVisibility();

  AppView& V;
  QTreeWidget* Tree = nullptr;
  IdentifyPanel* Panel = nullptr;
  vtkNew<vtkCityObjectTree> Objects;
  vtkSmartPointer<vtkPolyData> All; // the building's triangles, all of them
  std::set<std::string> Hidden, Isolated;
  vtkNew<vtkPolyDataMapper> HighlightMapper;
  vtkNew<vtkActor> HighlightActor;
};

#endif
