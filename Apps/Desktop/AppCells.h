// SPDX-License-Identifier: BSD-3-Clause
// Small pieces several controllers use: cells of a polydata by an array's
// value, an algorithm's first error as one line, a monotonic clock.
#ifndef AppCells_h
#define AppCells_h

#include "vtkCallbackCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <QString>

#include <functional>
#include <string>

class vtkAlgorithm;

namespace AppCells
{
/** Milliseconds of a steady clock (flights, progress throttling). */
double NowMs();

/** The cells whose integer cell array `name` equals (or, inverted, does not equal) `value`. */
vtkSmartPointer<vtkPolyData> CellsWith(vtkPolyData* all, const char* name, int value, bool invert);

/**
 * The cells of building `building` of the triangulated model whose
 * SurfaceId `keep` accepts (the model's own cells: threshold's output loses
 * the string ids).
 */
vtkSmartPointer<vtkPolyData> SurfacesWhere(
  vtkPolyData* model, int building, const std::function<bool(const std::string&)>& keep);
}

/**
 * An algorithm's first error (one line) for the message box, not the
 * terminal; the executive's "returned failure" dump after it only repeats it.
 */
class AlgorithmError
{
public:
  explicit AlgorithmError(vtkAlgorithm* algorithm);
  /** The error, or `otherwise` where the algorithm reported none. */
  QString Text(const char* otherwise) const
  {
    return QString::fromStdString(this->Message.empty() ? otherwise : this->Message);
  }

private:
  std::string Message;
  vtkNew<vtkCallbackCommand> OnError, Quiet;
};

#endif
