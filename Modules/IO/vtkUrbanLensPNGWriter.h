// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensPNGWriter
 * @brief   Writes an 8-bit image as PNG, to a file or to memory, fast.
 *
 * vtkPNGWriter leaves the choice of row filter to libpng, which tries all
 * five on every row: on a panorama (flat colours, long runs of one value)
 * that is most of the encoding time. This writer uses one filter (Up by
 * default) and zlib's run-length strategy at level 1: on the 7.2 MP Berlin
 * panorama 4-5 times as fast as vtkPNGWriter's defaults, for a file about
 * three times as large (0.10 MB instead of 0.035 MB); any PNG reader reads
 * it, pixel for pixel the same. Filter Adaptive, RunLength off and level 6
 * give libpng's defaults.
 *
 * Input: vtkImageData with unsigned char scalars of 1 to 4 components (grey,
 * grey + alpha, RGB, RGBA), one slice. VTK's rows run bottom up; the PNG's
 * first row is VTK's top row, as vtkPNGWriter writes it.
 */
#ifndef vtkUrbanLensPNGWriter_h
#define vtkUrbanLensPNGWriter_h

#include "UrbanLensIOModule.h"
#include "vtkSmartPointer.h" // Result
#include "vtkWriter.h"

#include <string>

class vtkUnsignedCharArray;

class URBANLENSIO_EXPORT vtkUrbanLensPNGWriter : public vtkWriter
{
public:
  static vtkUrbanLensPNGWriter* New();
  vtkTypeMacro(vtkUrbanLensPNGWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The file written, unless WriteToMemory is on. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** Encode into GetResult() instead of a file. Off by default. */
  vtkSetMacro(WriteToMemory, bool);
  vtkGetMacro(WriteToMemory, bool);
  vtkBooleanMacro(WriteToMemory, bool);
  ///@}

  /** The encoded PNG of the last Write() with WriteToMemory on. */
  vtkUnsignedCharArray* GetResult();

  ///@{
  /** zlib's level, 0 (stored) to 9. Default 1. */
  vtkSetClampMacro(CompressionLevel, int, 0, 9);
  vtkGetMacro(CompressionLevel, int);
  ///@}

  enum Filters
  {
    None = 0,
    Sub,
    Up,
    Average,
    Paeth,
    Adaptive // libpng's choice per row among all five (vtkPNGWriter's)
  };

  ///@{
  /** The PNG row filter. Default Up. */
  vtkSetClampMacro(Filter, int, None, Adaptive);
  vtkGetMacro(Filter, int);
  ///@}

  ///@{
  /** zlib's run-length strategy (Z_RLE) instead of its default. On by default. */
  vtkSetMacro(RunLength, bool);
  vtkGetMacro(RunLength, bool);
  vtkBooleanMacro(RunLength, bool);
  ///@}

  /** The last failure in one line ("FILE: cannot write: ..."); empty after a success. */
  const std::string& GetLastError() const { return this->LastError; }

protected:
  vtkUrbanLensPNGWriter();
  ~vtkUrbanLensPNGWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkUrbanLensPNGWriter(const vtkUrbanLensPNGWriter&) = delete;
  void operator=(const vtkUrbanLensPNGWriter&) = delete;

  char* FileName = nullptr;
  bool WriteToMemory = false;
  int CompressionLevel = 1;
  int Filter = Up;
  bool RunLength = true;
  vtkSmartPointer<vtkUnsignedCharArray> Result;
  std::string LastError;
};

#endif
