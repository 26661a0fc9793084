// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensImageReader.h"

#include "vtkCallbackCommand.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUrbanLensMessages.h"

#include <png.h>
// libjpeg after <cstdio>: its header needs FILE.
#include <cstdio>
#include <jpeglib.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

vtkStandardNewMacro(vtkUrbanLensImageReader);

namespace
{
std::string KindOf(mode_t mode)
{
  if (S_ISDIR(mode))
    return "a directory";
  if (S_ISFIFO(mode))
    return "a FIFO";
  if (S_ISSOCK(mode))
    return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode))
    return "a device";
  return "not a regular file";
}

// Opens without blocking (a FIFO would block open() itself) and checks the
// type on the descriptor, so a file swapped after the check cannot slip in.
int OpenRegular(
  const std::string& file, const char* what, bool allowEmpty, std::string& error, off_t& size)
{
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
  {
    error = file + ": cannot open" + what + ": " + std::strerror(errno);
    return -1;
  }
  struct stat st;
  if (::fstat(fd, &st) != 0)
  {
    error = file + ": cannot open" + what + ": " + std::strerror(errno);
    ::close(fd);
    return -1;
  }
  if (!S_ISREG(st.st_mode))
  {
    error = file + ": is " + KindOf(st.st_mode) + ", not a regular file";
    ::close(fd);
    return -1;
  }
  if (st.st_size == 0 && !allowEmpty)
  {
    error = file + ": file is empty";
    ::close(fd);
    return -1;
  }
  // Back to blocking reads for the decoder.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  size = st.st_size;
  return fd;
}

void PngError(png_structp png, png_const_charp message)
{
  auto* reason = static_cast<std::string*>(png_get_error_ptr(png));
  if (reason->empty())
    *reason = message;
  png_longjmp(png, 1);
}

void PngWarning(png_structp, png_const_charp)
{}

struct PngImage
{
  std::vector<unsigned char> Pixels; // rows top down
  std::vector<png_bytep> Rows;
  png_uint_32 Width = 0, Height = 0;
  int Components = 0, BytesPerSample = 1;
};

// libpng reports every error (truncation included) by longjmp to here. No
// C++ object with a destructor lives in this frame: the buffers belong to
// the caller, so a jump skips nothing.
bool DecodePNG(FILE* f, long long maximumPixels, PngImage& image, std::string& reason)
{
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reason, PngError, PngWarning);
  if (!png)
  {
    reason = "libpng cannot start";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png)))
  {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (reason.empty())
      reason = "libpng cannot start";
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  image.Width = png_get_image_width(png, info);
  image.Height = png_get_image_height(png, info);
  if (static_cast<long long>(image.Width) * image.Height > maximumPixels)
  {
    reason = std::to_string(image.Width) + " x " + std::to_string(image.Height) +
      " pixels exceed the limit of " + std::to_string(maximumPixels);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_expand(png); // palette -> RGB, grey < 8 bits -> 8 bits, tRNS -> alpha
  if (png_get_bit_depth(png, info) == 16)
    png_set_swap(png); // network byte order -> this (little-endian) host's unsigned short
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  image.Components = png_get_channels(png, info);
  image.BytesPerSample = png_get_bit_depth(png, info) == 16 ? 2 : 1;
  const std::size_t rowBytes = png_get_rowbytes(png, info);
  image.Pixels.resize(rowBytes * image.Height);
  image.Rows.resize(image.Height);
  for (png_uint_32 r = 0; r < image.Height; ++r)
    image.Rows[r] = &image.Pixels[r * rowBytes];
  png_read_image(png, image.Rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

struct JpegError
{
  jpeg_error_mgr Manager; // first: libjpeg hands back a pointer to it
  std::jmp_buf Jump;
  char Message[JMSG_LENGTH_MAX] = { 0 };
};

void JpegFail(j_common_ptr info)
{
  auto* e = reinterpret_cast<JpegError*>(info->err);
  if (!e->Message[0])
    (*info->err->format_message)(info, e->Message);
  std::longjmp(e->Jump, 1);
}

// Strict, as djpeg -strict: a corrupt-data warning (a truncated file among
// them) is an error, not an image padded with grey.
void JpegMessage(j_common_ptr info, int level)
{
  if (level < 0)
    JpegFail(info);
}

struct JpegImage
{
  std::vector<unsigned char> Pixels; // rows top down
  unsigned Width = 0, Height = 0;
  int Components = 0;
};

// libjpeg reports errors by longjmp to here; as for PNG, the buffers belong
// to the caller so that a jump skips no destructor. (VTK 9.1's JPEG reader
// leaks its decoder on a broken file: found by FuzzRasters.)
bool DecodeJPEG(FILE* f, long long maximumPixels, JpegImage& image, std::string& reason)
{
  jpeg_decompress_struct info;
  JpegError error;
  info.err = jpeg_std_error(&error.Manager);
  error.Manager.error_exit = JpegFail;
  error.Manager.emit_message = JpegMessage;
  if (setjmp(error.Jump))
  {
    reason = error.Message;
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_stdio_src(&info, f);
  jpeg_read_header(&info, TRUE);
  if (static_cast<long long>(info.image_width) * info.image_height > maximumPixels)
  {
    std::snprintf(error.Message, sizeof(error.Message), "%u x %u pixels exceed the limit of %lld",
      info.image_width, info.image_height, maximumPixels);
    reason = error.Message;
    jpeg_destroy_decompress(&info);
    return false;
  }
  if (info.jpeg_color_space != JCS_GRAYSCALE && info.jpeg_color_space != JCS_YCbCr &&
    info.jpeg_color_space != JCS_RGB)
  {
    reason = "only grey and colour (not CMYK) JPEG images are read";
    jpeg_destroy_decompress(&info);
    return false;
  }
  info.out_color_space = info.jpeg_color_space == JCS_GRAYSCALE ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&info);
  image.Width = info.output_width;
  image.Height = info.output_height;
  image.Components = info.output_components;
  const std::size_t rowBytes = static_cast<std::size_t>(image.Width) * image.Components;
  image.Pixels.resize(rowBytes * image.Height);
  while (info.output_scanline < info.output_height)
  {
    JSAMPROW row = &image.Pixels[info.output_scanline * rowBytes];
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

bool IsJPEG(int fd)
{
  unsigned char magic[3] = { 0 };
  return ::pread(fd, magic, sizeof(magic), 0) == 3 && magic[0] == 0xff && magic[1] == 0xd8 &&
    magic[2] == 0xff;
}

bool IsPNG(int fd)
{
  unsigned char magic[8] = { 0 };
  const ssize_t n = ::pread(fd, magic, sizeof(magic), 0);
  return n == 8 && png_sig_cmp(magic, 0, 8) == 0;
}

// Collects a VTK reader's error text instead of letting it reach the output window.
void KeepError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* text = static_cast<std::string*>(clientData);
  if (text->empty() && callData)
    *text = vtkUrbanLensMessages::MessageOf(static_cast<const char*>(callData));
}
}

bool vtkUrbanLensImageReader::CheckRegularFile(const std::string& file, std::string& error)
{
  off_t size = 0;
  const int fd = OpenRegular(file, "", true, error, size);
  if (fd < 0)
    return false;
  ::close(fd);
  return true;
}

bool vtkUrbanLensImageReader::ReadImage(
  const std::string& file, vtkImageData* output, std::string& error, long long maximumPixels)
{
  vtkNew<vtkUrbanLensImageReader> reader;
  reader->SetMaximumPixels(maximumPixels);
  const bool ok = reader->Read(file, output);
  error = reader->GetErrorMessage();
  return ok;
}

bool vtkUrbanLensImageReader::Read(const std::string& file, vtkImageData* output)
{
  output->Initialize();
  this->ErrorMessage.clear();
  off_t size = 0;
  const int fd = OpenRegular(file, " image", false, this->ErrorMessage, size);
  if (fd < 0)
    return false;
  if (IsPNG(fd))
  {
    FILE* f = ::fdopen(fd, "rb");
    if (!f)
    {
      this->ErrorMessage = file + ": cannot open image: " + std::strerror(errno);
      ::close(fd);
      return false;
    }
    PngImage png;
    std::string reason;
    bool ok = false;
    try
    {
      ok = DecodePNG(f, this->MaximumPixels, png, reason);
    }
    catch (const std::bad_alloc&)
    {
      reason = "out of memory";
    }
    std::fclose(f);
    if (!ok)
    {
      this->ErrorMessage = file + ": cannot read PNG image: " + reason;
      return false;
    }
    output->SetDimensions(static_cast<int>(png.Width), static_cast<int>(png.Height), 1);
    output->AllocateScalars(
      png.BytesPerSample == 2 ? VTK_UNSIGNED_SHORT : VTK_UNSIGNED_CHAR, png.Components);
    auto* dst = static_cast<unsigned char*>(output->GetScalarPointer());
    const std::size_t rowBytes =
      static_cast<std::size_t>(png.Width) * png.Components * png.BytesPerSample;
    for (png_uint_32 r = 0; r < png.Height; ++r) // VTK rows run bottom up
      std::memcpy(dst + (png.Height - 1 - r) * rowBytes, png.Rows[r], rowBytes);
    return true;
  }
  if (IsJPEG(fd))
  {
    FILE* f = ::fdopen(fd, "rb");
    if (!f)
    {
      this->ErrorMessage = file + ": cannot open image: " + std::strerror(errno);
      ::close(fd);
      return false;
    }
    JpegImage jpeg;
    std::string reason;
    bool ok = false;
    try
    {
      ok = DecodeJPEG(f, this->MaximumPixels, jpeg, reason);
    }
    catch (const std::bad_alloc&)
    {
      reason = "out of memory";
    }
    std::fclose(f);
    if (!ok)
    {
      this->ErrorMessage = file + ": cannot read JPEG image: " + reason;
      return false;
    }
    output->SetDimensions(static_cast<int>(jpeg.Width), static_cast<int>(jpeg.Height), 1);
    output->AllocateScalars(VTK_UNSIGNED_CHAR, jpeg.Components);
    auto* dst = static_cast<unsigned char*>(output->GetScalarPointer());
    const std::size_t rowBytes = static_cast<std::size_t>(jpeg.Width) * jpeg.Components;
    for (unsigned r = 0; r < jpeg.Height; ++r) // VTK rows run bottom up
      std::memcpy(dst + (jpeg.Height - 1 - r) * rowBytes, &jpeg.Pixels[r * rowBytes], rowBytes);
    return true;
  }
  ::close(fd);

  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(file.c_str()));
  if (!reader)
  {
    this->ErrorMessage = file + ": not an image format UrbanLens reads (PNG, JPEG, TIFF, BMP)";
    return false;
  }
  // Only readers that fail cleanly on broken files (found by FuzzRasters:
  // VTK 9.1's PNM reader loops forever on a header cut short, its MetaImage
  // and JPEG readers leak on malformed files; JPEG is decoded above).
  if (!reader->IsA("vtkTIFFReader") && !reader->IsA("vtkBMPReader"))
  {
    this->ErrorMessage = file + ": " + reader->GetClassName() +
      " images are not read (UrbanLens reads PNG, JPEG, TIFF and BMP)";
    return false;
  }
  std::string vtkError;
  vtkNew<vtkCallbackCommand> keep;
  keep->SetCallback(KeepError);
  keep->SetClientData(&vtkError);
  reader->AddObserver(vtkCommand::ErrorEvent, keep);
  reader->AddObserver(vtkCommand::WarningEvent, keep);
  reader->SetFileName(file.c_str());
  reader->UpdateInformation();
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  const long long w = static_cast<long long>(extent[1]) - extent[0] + 1;
  const long long h = static_cast<long long>(extent[3]) - extent[2] + 1;
  const long long d = static_cast<long long>(extent[5]) - extent[4] + 1;
  if (reader->GetErrorCode() != 0 || w <= 0 || h <= 0 || d <= 0)
  {
    this->ErrorMessage =
      file + ": cannot read image header" + (vtkError.empty() ? "" : ": " + vtkError);
    return false;
  }
  if (d > 1)
  {
    this->ErrorMessage = file + ": is a 3-D image (" + std::to_string(w) + " x " +
      std::to_string(h) + " x " + std::to_string(d) + "); a texture or raster is 2-D";
    return false;
  }
  if (w * h > this->MaximumPixels)
  {
    this->ErrorMessage = file + ": " + std::to_string(w) + " x " + std::to_string(h) +
      " pixels exceed the limit of " + std::to_string(this->MaximumPixels);
    return false;
  }
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3] = { 0, 0, 0 };
  img->GetDimensions(dims);
  if (reader->GetErrorCode() != 0 || !vtkError.empty() || !img->GetPointData()->GetScalars() ||
    dims[0] != w || dims[1] != h || dims[2] != 1)
  {
    this->ErrorMessage = file + ": cannot decode image" + (vtkError.empty() ? "" : ": " + vtkError);
    return false;
  }
  output->ShallowCopy(img);
  output->SetOrigin(0, 0, 0);
  output->SetSpacing(1, 1, 1);
  output->SetExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, 0);
  return true;
}

void vtkUrbanLensImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumPixels: " << this->MaximumPixels << "\n";
}
