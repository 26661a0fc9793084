/**
 * @class   vtkGBufferEXRWriter
 * @brief   Writes a panorama image with its G-buffers as one multi-channel OpenEXR file.
 *
 * Input: the vtkImageData of vtkMCOPPanorama. Channels (32-bit float):
 * `R`, `G`, `B`, `A` (Color / 255), `P.x`, `P.y`, `P.z` (WorldPosition, the
 * local frame), `N.x`, `N.y`, `N.z` (Normal), `Z` (Depth) and `CameraId`
 * (-1 on background). Scanlines run top to bottom as EXR expects (VTK's
 * images run bottom up, so rows are flipped). Header attributes let other
 * tools go back to the CRS: `urbanlens.origin` (V3d, CRS units),
 * `urbanlens.srsName`, `urbanlens.crs` (description), `urbanlens.epsg`,
 * `urbanlens.pixelSize` (m).
 *
 * The file is written to a temporary name beside the target and renamed
 * when complete, so a failure never leaves a half-written file.
 */
#ifndef vtkGBufferEXRWriter_h
#define vtkGBufferEXRWriter_h

#include "UrbanLensIOModule.h"
#include "vtkWriter.h"

class vtkImageData;

class URBANLENSIO_EXPORT vtkGBufferEXRWriter : public vtkWriter
{
public:
  static vtkGBufferEXRWriter* New();
  vtkTypeMacro(vtkGBufferEXRWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Output file name. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /** The message of the last failure, empty after success. */
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkGBufferEXRWriter() = default;
  ~vtkGBufferEXRWriter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkGBufferEXRWriter(const vtkGBufferEXRWriter&) = delete;
  void operator=(const vtkGBufferEXRWriter&) = delete;

  char* FileName = nullptr;
  std::string LastError;
};

#endif
