// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensImageReader
 * @brief   Reads a 2-D image (texture or raster) from an untrusted file, refusing what would crash
 * or exhaust memory.
 *
 * Every image UrbanLens reads comes from a file named by a CityGML model or
 * an index the user did not write, so it is treated as hostile:
 * - the path must be a regular file (a FIFO would block forever, a
 *   directory is no image), checked on the opened descriptor, not by name;
 * - PNG is decoded with libpng directly, under its error handler: VTK 9.1's
 *   vtkPNGReader crashes on a truncated file;
 * - the pixel count is checked from the header, before any pixel is
 *   decoded, against MaximumPixels (a 658 KB PNG can claim 25000 x 25000);
 * - JPEG, TIFF and BMP go through VTK's readers after the same header
 *   check; other formats are refused (VTK 9.1's PNM reader hangs on a cut
 *   header, its MetaImage reader leaks), and so is a volume (depth > 1, a
 *   multi-page TIFF): callers expect 2-D images.
 *
 * The output holds unsigned char or unsigned short scalars with 1 to 4
 * components, rows bottom up (VTK order). Errors are one line naming the file.
 */
#ifndef vtkUrbanLensImageReader_h
#define vtkUrbanLensImageReader_h

#include "UrbanLensCoreModule.h"
#include "vtkObject.h"

#include <string>

class vtkImageData;

class URBANLENSCORE_EXPORT vtkUrbanLensImageReader : public vtkObject
{
public:
  static vtkUrbanLensImageReader* New();
  vtkTypeMacro(vtkUrbanLensImageReader, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Default pixel limit: 16384 x 16384 / 4 = 64 Mi pixels, more than any façade photograph or
   * raster. */
  static constexpr long long DefaultMaximumPixels = 64LL * 1024 * 1024;

  ///@{
  /** Largest width x height accepted (checked from the header, before decoding). */
  vtkSetClampMacro(MaximumPixels, long long, 1, 1LL << 40);
  vtkGetMacro(MaximumPixels, long long);
  ///@}

  /** Reads `file` into `output`; false with ErrorMessage set (output then empty). */
  bool Read(const std::string& file, vtkImageData* output);
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /** One-call form with the given limit. */
  static bool ReadImage(const std::string& file, vtkImageData* output, std::string& error,
    long long maximumPixels = vtkUrbanLensImageReader::DefaultMaximumPixels);

  /**
   * True when `file` names a readable regular file (empty or not); otherwise
   * false with a one-line reason naming it and the OS error (for callers
   * that open a file with a library that would block on a FIFO).
   */
  static bool CheckRegularFile(const std::string& file, std::string& error);

protected:
  vtkUrbanLensImageReader() = default;
  ~vtkUrbanLensImageReader() override = default;

private:
  vtkUrbanLensImageReader(const vtkUrbanLensImageReader&) = delete;
  void operator=(const vtkUrbanLensImageReader&) = delete;

  long long MaximumPixels = DefaultMaximumPixels;
  std::string ErrorMessage;
};

#endif
