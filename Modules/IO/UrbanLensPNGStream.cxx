// SPDX-License-Identifier: BSD-3-Clause
#include "UrbanLensPNGStream.h"

#include <zlib.h>

#include <cerrno>
#include <csetjmp>
#include <cstring>

namespace urbanlens
{
PNGStream::~PNGStream()
{
  if (this->Png)
    png_destroy_write_struct(&this->Png, &this->Info);
  if (this->File)
    std::fclose(this->File);
}

bool PNGStream::Open(const std::string& path, int width, int height, int components,
  const PNGSettings& settings, std::string& error)
{
  this->File = std::fopen(path.c_str(), "wb");
  if (!this->File)
  {
    error = std::string("cannot write: ") + std::strerror(errno);
    return false;
  }
  return this->Start(width, height, components, settings, error);
}

bool PNGStream::Open(std::vector<unsigned char>& bytes, int width, int height, int components,
  const PNGSettings& settings, std::string& error)
{
  this->Memory = &bytes;
  return this->Start(width, height, components, settings, error);
}

bool PNGStream::Start(
  int width, int height, int components, const PNGSettings& settings, std::string& error)
{
  if (components < 1 || components > 4 || width < 1 || height < 1)
  {
    error = "cannot write a PNG of " + std::to_string(width) + " x " + std::to_string(height) +
      " pixels with " + std::to_string(components) + " components";
    return false;
  }
  this->Png = png_create_write_struct(
    PNG_LIBPNG_VER_STRING, this, &PNGStream::OnError, &PNGStream::OnWarning);
  this->Info = this->Png ? png_create_info_struct(this->Png) : nullptr;
  if (!this->Info)
  {
    error = "cannot start the PNG (out of memory)";
    return false;
  }
  if (!this->Begin(width, height, components, settings))
  {
    error = "cannot write the PNG: " + this->Message;
    return false;
  }
  return true;
}

bool PNGStream::Begin(int width, int height, int components, const PNGSettings& settings)
{
  if (setjmp(png_jmpbuf(this->Png)))
    return false;
  if (this->File)
    png_init_io(this->Png, this->File);
  else
    png_set_write_fn(this->Png, this, &PNGStream::ToMemory, &PNGStream::Flush);
  // libpng's default tries all five filters on every row and keeps the best:
  // on a panorama (flat colours, long runs) that costs four fifths of the
  // encoding for a file a few times smaller. One filter and zlib's run-length
  // strategy encode 4-5 times as fast (see Documentation/benchmarks.md).
  png_set_filter(this->Png, PNG_FILTER_TYPE_BASE, settings.Filter);
  png_set_compression_level(this->Png, settings.CompressionLevel);
  png_set_compression_strategy(this->Png, settings.RunLength ? Z_RLE : Z_DEFAULT_STRATEGY);
  static const int types[] = { PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
    PNG_COLOR_TYPE_RGB_ALPHA };
  png_set_IHDR(this->Png, this->Info, static_cast<png_uint_32>(width),
    static_cast<png_uint_32>(height), 8, types[components - 1], PNG_INTERLACE_NONE,
    PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(this->Png, this->Info);
  return true;
}

bool PNGStream::Rows(
  const unsigned char* rows, int count, std::ptrdiff_t rowBytes, std::string& error)
{
  if (setjmp(png_jmpbuf(this->Png)))
  {
    error = "cannot write the PNG: " + this->Message;
    return false;
  }
  for (int r = 0; r < count; ++r)
    png_write_row(this->Png, rows + r * rowBytes);
  return true;
}

bool PNGStream::Close(std::string& error)
{
  if (setjmp(png_jmpbuf(this->Png)))
  {
    error = "cannot finish the PNG: " + this->Message;
    return false;
  }
  png_write_end(this->Png, this->Info);
  png_destroy_write_struct(&this->Png, &this->Info);
  this->Png = nullptr;
  if (!this->File)
    return true;
  const bool flushed = std::fflush(this->File) == 0 && !std::ferror(this->File);
  const int saved = errno;
  const bool closed = std::fclose(this->File) == 0;
  this->File = nullptr;
  if (!flushed || !closed)
  {
    error = std::string("cannot write the PNG: ") + std::strerror(flushed ? errno : saved);
    return false;
  }
  return true;
}

void PNGStream::OnError(png_structp png, png_const_charp message)
{
  auto* self = static_cast<PNGStream*>(png_get_error_ptr(png));
  // A failed fwrite shows as libpng's "Write Error": the OS says why.
  self->Message =
    std::string(message) + (errno ? std::string(" (") + std::strerror(errno) + ")" : "");
  png_longjmp(png, 1);
}

void PNGStream::ToMemory(png_structp png, png_bytep data, png_size_t size)
{
  auto* self = static_cast<PNGStream*>(png_get_io_ptr(png));
  self->Memory->insert(self->Memory->end(), data, data + size);
}
}
