// SPDX-License-Identifier: BSD-3-Clause
// An RGBA (or grey, grey+alpha, RGB) PNG written row by row, to a file or to
// memory, with the encoder settings every UrbanLens PNG uses. Shared by
// vtkUrbanLensPNGWriter (a whole image) and vtkPanoramaTileWriter (bands of
// tiles), so that both write the same bytes for the same pixels.
#ifndef UrbanLensPNGStream_h
#define UrbanLensPNGStream_h

#include <png.h>

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace urbanlens
{
struct PNGSettings
{
  int CompressionLevel = 1;
  int Filter = PNG_FILTER_UP; // a libpng filter mask; PNG_ALL_FILTERS = libpng's adaptive choice
  bool RunLength = true;      // zlib's Z_RLE strategy
};

// libpng reports errors by longjmp: every call into it sits in a member of
// its own with its setjmp, and nothing with a destructor lives in those frames.
class PNGStream
{
public:
  ~PNGStream();
  /** A file at `path` (created or truncated); false with a reason in `error`. */
  bool Open(const std::string& path, int width, int height, int components,
    const PNGSettings& settings, std::string& error);
  /** In memory: the bytes arrive in `bytes` (appended) until Close(). */
  bool Open(std::vector<unsigned char>& bytes, int width, int height, int components,
    const PNGSettings& settings, std::string& error);
  /** `count` rows, top row first, each `rowBytes` apart. */
  bool Rows(const unsigned char* rows, int count, std::ptrdiff_t rowBytes, std::string& error);
  bool Close(std::string& error);

private:
  bool Start(
    int width, int height, int components, const PNGSettings& settings, std::string& error);
  bool Begin(int width, int height, int components, const PNGSettings& settings);
  static void OnError(png_structp png, png_const_charp message);
  static void OnWarning(png_structp, png_const_charp) {}
  static void ToMemory(png_structp png, png_bytep data, png_size_t size);
  static void Flush(png_structp) {}

  std::FILE* File = nullptr;
  std::vector<unsigned char>* Memory = nullptr;
  png_structp Png = nullptr;
  png_infop Info = nullptr;
  std::string Message;
};
}

#endif
