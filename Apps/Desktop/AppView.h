// SPDX-License-Identifier: BSD-3-Clause
// What the main window's controllers share: the open file's pipeline, the
// building shown and the two views' VTK objects. MainWindow owns one (as a
// base, so that its own code names them as before); a test builds one alone
// to drive a controller without the window (its render windows then have
// no GL context and Render() does nothing).
#ifndef AppView_h
#define AppView_h

#include "Readout.h"

#include "vtkActor.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCitySession.h" // vtkCitySessionReader
#include "vtkFacadeExtractor.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMeasurementSnap.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPanoramaNavigation.h"
#include "vtkPanoramaPass.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <QString>

#include <functional>

struct AppView
{
  // The open file: replaced as a whole by every successful open (a failed one leaves them).
  vtkSmartPointer<vtkCitySessionReader> Reader = vtkSmartPointer<vtkCityGMLBuildingReader>::New();
  vtkSmartPointer<vtkFacadeExtractor> Extractor = vtkSmartPointer<vtkFacadeExtractor>::New();
  vtkSmartPointer<vtkCityGMLTriangulator> Triangulator =
    vtkSmartPointer<vtkCityGMLTriangulator>::New();
  QString FileName;
  int Building = -1; ///< the shown building's index; -1 before the first open
  Readout Where;     ///< coordinates and surfaces under a point of the open file
  vtkNew<vtkMeasurementSnap> Snapper;

  // The detail view: the selected building and its neighbours.
  vtkNew<vtkGenericOpenGLRenderWindow> DetailWindow;
  vtkNew<vtkRenderer> DetailRenderer;
  vtkNew<vtkPolyDataMapper> SelectedMapper;
  vtkNew<vtkActor> SelectedActor;
  vtkNew<vtkPolyDataMapper> NeighbourMapper;
  vtkNew<vtkActor> NeighbourActor;

  // The overview: the panorama, its navigation (picking on the G-buffers)
  // and a layer above it for labels.
  vtkNew<vtkGenericOpenGLRenderWindow> OverviewWindow;
  vtkNew<vtkOpenGLRenderer> OverviewRenderer;
  vtkNew<vtkRenderer> OverviewLabelRenderer;
  vtkNew<vtkPanoramaPass> Pass;
  vtkNew<vtkPanoramaNavigation> Navigation;

  /** A message in the status bar for `milliseconds` (0: until the next). */
  std::function<void(const QString&, int)> ShowMessage = [](const QString&, int) {};
  /** An error for the user (the message box); false, for the failure paths. */
  std::function<bool(const QString&)> Report = [](const QString&) { return false; };

  void RenderAll()
  {
    this->DetailWindow->Render();
    this->OverviewWindow->Render();
  }
};

#endif
