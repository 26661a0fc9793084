// SPDX-License-Identifier: BSD-3-Clause
// vtkUrbanLensPNGWriter against libpng's own reading through VTK's
// vtkPNGReader (the oracle: an independent decoder): every pixel of every
// channel count comes back, the rows the right way up, and in the same
// orientation as vtkPNGWriter writes them; bad input is one error, no file.
#include "vtkUrbanLensPNGWriter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

namespace
{
// A W x H image of `components` channels: noise in one half (no filter helps),
// flat runs in the other (what panoramas are made of).
vtkSmartPointer<vtkImageData> TestImage(int W, int H, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(W, H, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, components);
  auto* s = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  std::mt19937 random(17);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < components; ++c)
        s->SetValue((static_cast<vtkIdType>(y) * W + x) * components + c,
          x < W / 2 ? static_cast<unsigned char>(random() & 0xff)
                    : static_cast<unsigned char>(40 * c + (y / 7) * 13));
  return image;
}

vtkSmartPointer<vtkImageData> Decode(vtkUnsignedCharArray* bytes)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetMemoryBuffer(bytes->GetPointer(0));
  reader->SetMemoryBufferLength(bytes->GetNumberOfValues());
  reader->Update();
  return reader->GetOutput();
}

void ExpectSamePixels(vtkImageData* a, vtkImageData* b)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  ASSERT_EQ(da[0], db[0]);
  ASSERT_EQ(da[1], db[1]);
  auto* sa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* sb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  ASSERT_TRUE(sa && sb);
  ASSERT_EQ(sa->GetNumberOfComponents(), sb->GetNumberOfComponents());
  ASSERT_EQ(sa->GetNumberOfValues(), sb->GetNumberOfValues());
  vtkIdType differing = 0;
  for (vtkIdType i = 0; i < sa->GetNumberOfValues(); ++i)
    differing += sa->GetValue(i) != sb->GetValue(i);
  EXPECT_EQ(differing, 0);
}
}

TEST(UrbanLensPNGWriter, EveryChannelCountReadsBackPixelForPixel)
{
  for (int components = 1; components <= 4; ++components)
    for (int filter = vtkUrbanLensPNGWriter::None; filter <= vtkUrbanLensPNGWriter::Adaptive;
         ++filter)
    {
      SCOPED_TRACE(
        "components " + std::to_string(components) + ", filter " + std::to_string(filter));
      vtkSmartPointer<vtkImageData> image = TestImage(97, 61, components);
      vtkNew<vtkUrbanLensPNGWriter> writer;
      writer->SetInputData(image);
      writer->WriteToMemoryOn();
      writer->SetFilter(filter);
      writer->SetRunLength(filter % 2 == 0);
      writer->Write();
      ASSERT_TRUE(writer->GetLastError().empty()) << writer->GetLastError();
      ASSERT_NE(writer->GetResult(), nullptr);
      ExpectSamePixels(image, Decode(writer->GetResult()));
    }
}

// The same picture as vtkPNGWriter's once decoded (rows included: VTK's last
// row is the file's first), in fewer microseconds: only the bytes differ.
TEST(UrbanLensPNGWriter, DecodesAsVtkPNGWritersFileDoes)
{
  vtkSmartPointer<vtkImageData> image = TestImage(300, 40, 4);
  vtkNew<vtkUrbanLensPNGWriter> ours;
  ours->SetInputData(image);
  ours->WriteToMemoryOn();
  ours->Write();
  vtkNew<vtkPNGWriter> stock;
  stock->SetInputData(image);
  stock->WriteToMemoryOn();
  stock->Write();
  ASSERT_NE(ours->GetResult(), nullptr);
  ExpectSamePixels(Decode(stock->GetResult()), Decode(ours->GetResult()));
}

TEST(UrbanLensPNGWriter, FileAndMemoryHoldTheSameBytes)
{
  const std::string path = std::string(URBANLENS_TEMP_DIR) + "/png_writer_file.png";
  std::remove(path.c_str());
  vtkSmartPointer<vtkImageData> image = TestImage(64, 33, 3);
  vtkNew<vtkUrbanLensPNGWriter> toFile;
  toFile->SetInputData(image);
  toFile->SetFileName(path.c_str());
  toFile->Write();
  ASSERT_TRUE(toFile->GetLastError().empty()) << toFile->GetLastError();
  vtkNew<vtkUrbanLensPNGWriter> toMemory;
  toMemory->SetInputData(image);
  toMemory->WriteToMemoryOn();
  toMemory->Write();
  std::FILE* f = std::fopen(path.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  std::string bytes;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), f)) > 0;)
    bytes.append(buffer, n);
  std::fclose(f);
  vtkUnsignedCharArray* memory = toMemory->GetResult();
  ASSERT_EQ(bytes.size(), static_cast<std::size_t>(memory->GetNumberOfValues()));
  EXPECT_EQ(bytes, std::string(reinterpret_cast<const char*>(memory->GetPointer(0)), bytes.size()));
  std::remove(path.c_str());
}

TEST(UrbanLensPNGWriter, FloatScalarsAndUnwritablePathsAreOneErrorEach)
{
  vtkNew<vtkImageData> floats;
  floats->SetDimensions(4, 4, 1);
  floats->AllocateScalars(VTK_FLOAT, 1);
  vtkNew<vtkUrbanLensPNGWriter> writer;
  // Each failure is one error event (vtkErrorMacro), counted here instead of printed.
  int errors = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&errors);
  count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  writer->AddObserver(vtkCommand::ErrorEvent, count);
  writer->SetInputData(floats);
  writer->WriteToMemoryOn();
  writer->Write();
  EXPECT_NE(
    writer->GetLastError().find("not one slice of unsigned char scalars"), std::string::npos)
    << writer->GetLastError();
  EXPECT_EQ(writer->GetResult(), nullptr);
  vtkSmartPointer<vtkImageData> image = TestImage(8, 8, 4);
  writer->SetInputData(image);
  writer->WriteToMemoryOff();
  writer->SetFileName("/proc/no/such/dir.png");
  writer->Write();
  EXPECT_EQ(writer->GetLastError().rfind("/proc/no/such/dir.png: cannot write: ", 0), 0u)
    << writer->GetLastError();
  EXPECT_EQ(errors, 2);
  // Settings are clamped, as VTK's bounded settings are.
  writer->SetCompressionLevel(12);
  EXPECT_EQ(writer->GetCompressionLevel(), 9);
  writer->SetFilter(-1);
  EXPECT_EQ(writer->GetFilter(), vtkUrbanLensPNGWriter::None);
}
