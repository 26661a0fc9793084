#include "DetailStyle.h"

#include "vtkObjectFactory.h"
#include "vtkRenderWindowInteractor.h"

#include <cstdlib>

vtkStandardNewMacro(DetailStyle);

void DetailStyle::OnLeftButtonDown()
{
  this->Interactor->GetEventPosition(this->Press);
  this->Down = true;
  this->Superclass::OnLeftButtonDown();
}

void DetailStyle::OnLeftButtonUp()
{
  this->Superclass::OnLeftButtonUp();
  const int* p = this->Interactor->GetEventPosition();
  if (this->Down && std::abs(p[0] - this->Press[0]) <= 3 && std::abs(p[1] - this->Press[1]) <= 3 && this->Click)
    this->Click(p[0], p[1]);
  this->Down = false;
}

void DetailStyle::OnMouseMove()
{
  this->Superclass::OnMouseMove();
  if (!this->Down && this->Hover)
    this->Hover(this->Interactor->GetEventPosition()[0], this->Interactor->GetEventPosition()[1]);
}
