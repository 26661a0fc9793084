// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPanoramaAppearance.h"

#include "vtkUrbanLensPalette.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensImageReader.h"
#include <vtksys/SystemTools.hxx>

#include <algorithm>

vtkStandardNewMacro(vtkPanoramaAppearance);

void vtkPanoramaAppearance::GetCellColor(vtkUnsignedCharArray* materials,
  vtkUnsignedCharArray* types, const unsigned char fallback[4], vtkIdType cell,
  unsigned char rgba[4])
{
  if (materials && materials->GetValue(4 * cell + 3) > 0)
  {
    for (int k = 0; k < 4; ++k)
      rgba[k] = materials->GetValue(4 * cell + k);
  }
  else if (types)
  {
    vtkUrbanLensPalette::GetSurfaceColor(types->GetValue(cell), rgba);
    rgba[3] = 255;
  }
  else
  {
    std::copy(fallback, fallback + 4, rgba);
  }
}

vtkSmartPointer<vtkUnsignedCharArray> vtkPanoramaAppearance::NewAppearanceColors(
  vtkPolyData* polydata)
{
  auto* types =
    vtkUnsignedCharArray::SafeDownCast(polydata->GetCellData()->GetArray("SurfaceType"));
  auto* materials =
    vtkUnsignedCharArray::SafeDownCast(polydata->GetCellData()->GetArray("MaterialColor"));
  unsigned char other[4] = { 0, 0, 0, 255 };
  vtkUrbanLensPalette::GetSurfaceColor(0, other);
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("AppearanceColor");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(polydata->GetNumberOfCells());
  for (vtkIdType c = 0; c < polydata->GetNumberOfCells(); ++c)
  {
    unsigned char rgba[4];
    GetCellColor(materials, types, other, c, rgba);
    for (int k = 0; k < 3; ++k)
      colors->SetValue(3 * c + k, rgba[k]);
  }
  return colors;
}

vtkUnsignedCharArray* vtkPanoramaAppearance::GetMaterials(vtkPolyData* polydata) const
{
  // X3DMaterial colours belong to the appearance, shown with the photographs.
  return this->UseTextures
    ? vtkUnsignedCharArray::SafeDownCast(polydata->GetCellData()->GetArray("MaterialColor"))
    : nullptr;
}

void vtkPanoramaAppearance::ClearPhotos()
{
  this->PhotoLayers = 0;
  this->PhotoFiles = 0;
  this->MissingPhotos = 0;
  this->FirstMissingPhoto.clear();
  this->PhotoTexels.clear();
}

std::vector<int> vtkPanoramaAppearance::AddPhotos(vtkPolyData* pd)
{
  std::vector<int> layerOf;
  auto* textureIndex = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("TextureIndex"));
  auto* files = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("TextureFiles"));
  vtkDataArray* tcoords = pd->GetPointData()->GetTCoords();
  if (!this->UseTextures || !textureIndex || !files || !tcoords)
    return layerOf;
  constexpr std::size_t layerSize = static_cast<std::size_t>(PhotoSize) * PhotoSize * 4;
  for (vtkIdType f = 0; f < files->GetNumberOfValues(); ++f)
  {
    const std::string& file = files->GetValue(f);
    // Safe reader: size limit, no FIFO, no crash on a truncated PNG.
    vtkNew<vtkImageData> img;
    std::string imageError;
    int layer = -1;
    if (vtkUrbanLensImageReader::ReadImage(file, img, imageError))
    {
      if (img->GetNumberOfPoints() > 0 && img->GetPointData()->GetScalars())
      {
        this->PhotoTexels.resize((this->PhotoLayers + 1) * layerSize);
        Resample(img, &this->PhotoTexels[this->PhotoLayers * layerSize]);
        layer = this->PhotoLayers++;
      }
    }
    ++this->PhotoFiles;
    if (layer < 0 && this->MissingPhotos++ == 0)
      this->FirstMissingPhoto = imageError.empty() ? file : imageError;
    layerOf.push_back(layer);
  }
  return layerOf;
}

void vtkPanoramaAppearance::Resample(vtkImageData* image, unsigned char* out)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int comps = scalars->GetNumberOfComponents();
  for (int y = 0; y < PhotoSize; ++y)
  {
    const double fy = std::max(0.0, (y + 0.5) * dims[1] / PhotoSize - 0.5);
    const int y0 = std::min(static_cast<int>(fy), dims[1] - 1), y1 = std::min(y0 + 1, dims[1] - 1);
    const double wy = fy - y0;
    for (int x = 0; x < PhotoSize; ++x)
    {
      const double fx = std::max(0.0, (x + 0.5) * dims[0] / PhotoSize - 0.5);
      const int x0 = std::min(static_cast<int>(fx), dims[0] - 1),
                x1 = std::min(x0 + 1, dims[0] - 1);
      const double wx = fx - x0;
      for (int c = 0; c < 4; ++c)
      {
        if (c >= comps || (comps < 3 && c < 3 && c > 0))
        {
          // grey images: repeat the grey; missing alpha: opaque
          out[4 * (y * PhotoSize + x) + c] = c == 3 ? 255 : out[4 * (y * PhotoSize + x)];
          continue;
        }
        auto at = [&](int xx, int yy) {
          return scalars->GetComponent(static_cast<vtkIdType>(yy) * dims[0] + xx, c);
        };
        const double v = (1 - wy) * ((1 - wx) * at(x0, y0) + wx * at(x1, y0)) +
          wy * ((1 - wx) * at(x0, y1) + wx * at(x1, y1));
        out[4 * (y * PhotoSize + x) + c] =
          static_cast<unsigned char>(std::min(255.0, std::max(0.0, v + 0.5)));
      }
    }
  }
}

void vtkPanoramaAppearance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseTextures: " << (this->UseTextures ? "On" : "Off") << "\n";
  os << indent << "PhotoSize: " << PhotoSize << "\n";
  os << indent << "PhotoLayers: " << this->PhotoLayers << "\n";
  os << indent << "PhotoFiles: " << this->PhotoFiles << "\n";
  os << indent << "MissingPhotos: " << this->MissingPhotos << "\n";
  os << indent << "FirstMissingPhoto: " << this->FirstMissingPhoto << "\n";
}
