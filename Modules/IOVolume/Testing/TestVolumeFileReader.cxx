// vtkShadeKitVolumeFileReader: each format on files written here with a known voxel-to-patient
// matrix (each voxel's value names its file index, so where it lands can be checked against
// the matrix the file states), the real volumes the build copies from Debian's packages,
// pydicom's DICOM test files, and bad input made by corrupting or cutting valid files.
#include "vtkShadeKitINRReader.h"
#include "vtkShadeKitVolumeFileReader.h"
#include "vtkShadeKitVolumeHeader.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMetaImageWriter.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkXMLImageDataWriter.h"

#include "vtkDICOMCTGenerator.h"
#include "vtkDICOMReader.h"
#include "vtkDICOMUtilities.h"
#include "vtkDICOMWriter.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <dirent.h>
#include <sys/stat.h>

namespace
{
const std::string Temp = std::string(SHADEKIT_TEST_TEMP_DIR) + "/volume_";
const std::string External = std::string(SHADEKIT_EXTERNAL_DATA_DIR) + "/";

using Vec3 = std::array<double, 3>;
using Affine = std::array<std::array<double, 4>, 3>; // file index (i,j,k,1) -> patient point

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void Write(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

void WriteGzip(const std::string& path, const std::string& bytes)
{
  gzFile file = gzopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(gzwrite(file, bytes.data(), static_cast<unsigned>(bytes.size())), static_cast<int>(bytes.size()));
  gzclose(file);
}

// A reader that has run on `path`.
vtkSmartPointer<vtkShadeKitVolumeFileReader> Read(const std::string& path)
{
  auto reader = vtkSmartPointer<vtkShadeKitVolumeFileReader>::New();
  reader->SetFileName(path);
  reader->Update();
  return reader;
}

// The error it gives: must start with the file's name.
std::string ErrorOf(const std::string& path, std::uint64_t memoryLimit = 0)
{
  vtkNew<vtkShadeKitVolumeFileReader> reader;
  reader->SetFileName(path);
  if (memoryLimit)
  {
    reader->SetMemoryLimit(memoryLimit);
  }
  reader->Update();
  const std::string error = reader->GetErrorMessage();
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << "'" << error << "' does not start with the file name";
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0) << "partial output for " << path;
  EXPECT_EQ(reader->GetFormat(), "");
  return error;
}

#define EXPECT_ERROR(path, text)                                                                                       \
  do                                                                                                                   \
  {                                                                                                                    \
    const std::string error_ = ErrorOf(path);                                                                          \
    EXPECT_NE(error_.find(text), std::string::npos) << "'" << error_ << "' lacks '" << (text) << "'";                  \
  } while (false)

// Where the output puts voxel `ijk` (its own index).
Vec3 PhysicalPoint(vtkImageData* image, const int ijk[3])
{
  const double* o = image->GetOrigin();
  const double* s = image->GetSpacing();
  const double* d = image->GetDirectionMatrix()->GetData();
  Vec3 p;
  for (int r = 0; r < 3; ++r)
  {
    p[r] = o[r] + d[3 * r] * s[0] * ijk[0] + d[3 * r + 1] * s[1] * ijk[1] + d[3 * r + 2] * s[2] * ijk[2];
  }
  return p;
}

// Every voxel's value is Code(file index): finds each in the output and checks that it lies
// where `affine` (times `flip`, per row) puts that file index.
double Code(int i, int j, int k)
{
  return i + 10 * j + 100 * k;
}

void ExpectVoxelsWhereTheMatrixSays(vtkImageData* image, const int fileDims[3], const Affine& affine, const Vec3& flip,
                                    double tolerance, double offset = 0)
{
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0] * dims[1] * dims[2], fileDims[0] * fileDims[1] * fileDims[2]);
  int checked = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const int ijk[3] = { i, j, k };
        const int code = static_cast<int>(std::lround(image->GetScalarComponentAsDouble(i, j, k, 0) - offset));
        const int fi = code % 10, fj = (code / 10) % 10, fk = code / 100;
        ASSERT_TRUE(fi < fileDims[0] && fj < fileDims[1] && fk < fileDims[2]) << "value " << code;
        const Vec3 p = PhysicalPoint(image, ijk);
        for (int r = 0; r < 3; ++r)
        {
          const double expected = flip[r] * (affine[r][0] * fi + affine[r][1] * fj + affine[r][2] * fk + affine[r][3]);
          ASSERT_NEAR(p[r], expected, tolerance)
            << "voxel " << i << "," << j << "," << k << " (file " << fi << "," << fj << "," << fk << ") axis " << r;
        }
        ++checked;
      }
  EXPECT_EQ(checked, fileDims[0] * fileDims[1] * fileDims[2]);
}

// A rotation: about the axis (1,2,3) by 0.7 rad.
std::array<std::array<double, 3>, 3> Rotation()
{
  double axis[3] = { 1, 2, 3 };
  const double n = std::sqrt(14.0);
  for (double& a : axis)
    a /= n;
  const double c = std::cos(0.7), s = std::sin(0.7), t = 1 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  return { { { t * x * x + c, t * x * y - s * z, t * x * z + s * y },
             { t * x * y + s * z, t * y * y + c, t * y * z - s * x },
             { t * x * z - s * y, t * y * z + s * x, t * z * z + c } } };
}

// --- NIfTI-1 written byte by byte ------------------------------------------------------------
struct NIfTI
{
  short Dims[3] = { 4, 3, 5 };
  short Datatype = 16; // float32
  short Bitpix = 32;
  float PixDim[4] = { 1, 1.5f, 2.0f, 2.5f }; // pixdim[0] is qfac
  short QFormCode = 0, SFormCode = 0;
  float SclSlope = 1, SclInter = 0;
  float Quatern[3] = { 0, 0, 0 }, QOffset[3] = { 0, 0, 0 };
  float SRow[3][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 } };

  template <typename T>
  static void Put(std::string& b, size_t at, T value)
  {
    std::memcpy(&b[at], &value, sizeof(T));
  }

  std::string Bytes(const std::vector<float>* values = nullptr) const
  {
    std::string b(352, '\0');
    Put<std::int32_t>(b, 0, 348);
    Put<std::int16_t>(b, 40, 3);
    for (int k = 0; k < 3; ++k)
      Put<std::int16_t>(b, 42 + 2 * k, this->Dims[k]);
    for (int k = 3; k < 7; ++k)
      Put<std::int16_t>(b, 42 + 2 * k, 1);
    Put<std::int16_t>(b, 70, this->Datatype);
    Put<std::int16_t>(b, 72, this->Bitpix);
    for (int k = 0; k < 4; ++k)
      Put<float>(b, 76 + 4 * k, this->PixDim[k]);
    Put<float>(b, 108, 352.0f);
    Put<float>(b, 112, this->SclSlope);
    Put<float>(b, 116, this->SclInter);
    Put<std::int16_t>(b, 252, this->QFormCode);
    Put<std::int16_t>(b, 254, this->SFormCode);
    for (int k = 0; k < 3; ++k)
    {
      Put<float>(b, 256 + 4 * k, this->Quatern[k]);
      Put<float>(b, 268 + 4 * k, this->QOffset[k]);
      for (int c = 0; c < 4; ++c)
        Put<float>(b, 280 + 16 * k + 4 * c, this->SRow[k][c]);
    }
    std::memcpy(&b[344], "n+1\0", 4);
    // Absurd sizes get no voxels: their tests cut the file after the header anyway.
    const std::int64_t declared = std::int64_t(this->Dims[0]) * this->Dims[1] * this->Dims[2];
    const int n = declared > (1 << 20) || declared < 0 ? 0 : static_cast<int>(declared);
    for (int v = 0; v < n; ++v)
    {
      const int i = v % this->Dims[0], j = (v / this->Dims[0]) % this->Dims[1], k = v / (this->Dims[0] * this->Dims[1]);
      const float value = values ? (*values)[static_cast<size_t>(v)] : static_cast<float>(Code(i, j, k));
      b.append(reinterpret_cast<const char*>(&value), 4);
    }
    return b;
  }

  Affine SForm() const
  {
    Affine a;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        a[r][c] = this->SRow[r][c];
    return a;
  }

  // NIfTI's method 2: R(quaternion) diag(pixdim) with qfac on k, plus the offset.
  Affine QForm() const
  {
    const double b = this->Quatern[0], c = this->Quatern[1], d = this->Quatern[2];
    const double a = std::sqrt(std::max(0.0, 1 - b * b - c * c - d * d));
    const double R[3][3] = { { a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c) },
                             { 2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b) },
                             { 2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b } };
    const double qfac = this->PixDim[0] < 0 ? -1 : 1;
    const double scale[3] = { this->PixDim[1], this->PixDim[2], qfac * this->PixDim[3] };
    Affine m;
    for (int r = 0; r < 3; ++r)
    {
      for (int col = 0; col < 3; ++col)
        m[r][col] = R[r][col] * scale[col];
      m[r][3] = this->QOffset[r];
    }
    return m;
  }
};

const Vec3 RasToLps = { -1, -1, 1 };
const Vec3 Same = { 1, 1, 1 };

// An sform with rotation, translation and anisotropic scale (determinant `sign`).
NIfTI ObliqueSForm(double sign)
{
  NIfTI n;
  n.SFormCode = 1;
  const auto R = Rotation();
  const double scale[3] = { 1.5, 2.0, 2.5 * sign };
  const double t[3] = { -30.5, 12.25, 7.0 };
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
      n.SRow[r][c] = static_cast<float>(R[r][c] * scale[c]);
    n.SRow[r][3] = static_cast<float>(t[r]);
  }
  return n;
}
} // namespace

// --- NIfTI ------------------------------------------------------------------------------------
TEST(VolumeFileReader, NIfTISFormPlacesEachVoxelWhereTheFileSays)
{
  for (double sign : { 1.0, -1.0 }) // a negative determinant makes VTK's reader reverse the slices
  {
    const NIfTI n = ObliqueSForm(sign);
    const std::string path = Temp + (sign > 0 ? "sform.nii" : "sform_flipped.nii");
    Write(path, n.Bytes());
    auto reader = Read(path);
    ASSERT_EQ(reader->GetErrorMessage(), "");
    EXPECT_EQ(reader->GetFormat(), "NIfTI-1");
    EXPECT_EQ(reader->GetFileScalarType(), VTK_FLOAT);
    const int dims[3] = { 4, 3, 5 };
    ExpectVoxelsWhereTheMatrixSays(reader->GetOutput(), dims, n.SForm(), RasToLps, 1e-4);
    // the sform's scale went into the spacing: unit columns
    const double* d = reader->GetOutput()->GetDirectionMatrix()->GetData();
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(d[c] * d[c] + d[3 + c] * d[3 + c] + d[6 + c] * d[6 + c], 1.0, 1e-6);
  }
}

TEST(VolumeFileReader, NIfTIQFormWithQFacMinusOne)
{
  for (float qfac : { 1.0f, -1.0f })
  {
    NIfTI n;
    n.QFormCode = 1;
    n.PixDim[0] = qfac;
    n.Quatern[0] = 0.2f;
    n.Quatern[1] = -0.3f;
    n.Quatern[2] = 0.5f;
    n.QOffset[0] = 10;
    n.QOffset[1] = -20;
    n.QOffset[2] = 30.5f;
    const std::string path = Temp + (qfac > 0 ? "qform.nii" : "qform_qfac.nii");
    Write(path, n.Bytes());
    auto reader = Read(path);
    ASSERT_EQ(reader->GetErrorMessage(), "");
    const int dims[3] = { 4, 3, 5 };
    ExpectVoxelsWhereTheMatrixSays(reader->GetOutput(), dims, n.QForm(), RasToLps, 1e-4);
  }
}

TEST(VolumeFileReader, NIfTISFormWinsOverQForm)
{
  NIfTI n = ObliqueSForm(1);
  n.QFormCode = 1;
  n.QOffset[0] = 1000; // a different place: must be ignored
  const std::string path = Temp + "sform_and_qform.nii";
  Write(path, n.Bytes());
  auto reader = Read(path);
  ASSERT_EQ(reader->GetErrorMessage(), "");
  const int dims[3] = { 4, 3, 5 };
  ExpectVoxelsWhereTheMatrixSays(reader->GetOutput(), dims, n.SForm(), RasToLps, 1e-4);
}

TEST(VolumeFileReader, NIfTIWithoutOrientationIsIdentity)
{
  NIfTI n;
  const std::string path = Temp + "no_orientation.nii";
  Write(path, n.Bytes());
  auto reader = Read(path);
  ASSERT_EQ(reader->GetErrorMessage(), "");
  Affine scale{};
  for (int r = 0; r < 3; ++r)
    scale[r][r] = n.PixDim[r + 1];
  const int dims[3] = { 4, 3, 5 };
  ExpectVoxelsWhereTheMatrixSays(reader->GetOutput(), dims, scale, Same, 1e-6);
}

// Through VTK's own writer: its matrices map VTK's data coordinates (index x spacing) to RAS.
TEST(VolumeFileReader, NIfTIRoundTripThroughVTKsWriter)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 3, 5);
  image->SetSpacing(0.8, 1.7, 3.1);
  image->AllocateScalars(VTK_SHORT, 1);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i)
        image->SetScalarComponentFromDouble(i, j, k, 0, Code(i, j, k));
  const auto R = Rotation();
  vtkNew<vtkMatrix4x4> matrix;
  const double t[3] = { 5.5, -7.25, 100 };
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
      matrix->SetElement(r, c, R[r][c]);
    matrix->SetElement(r, 3, t[r]);
  }
  for (const char* which : { "sform", "qform" })
  {
    const std::string path = Temp + "vtk_" + which + ".nii.gz";
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(path.c_str());
    if (std::string(which) == "sform")
      writer->SetSFormMatrix(matrix);
    else
      writer->SetQFormMatrix(matrix);
    writer->Write();
    auto reader = Read(path);
    ASSERT_EQ(reader->GetErrorMessage(), "") << which;
    EXPECT_EQ(reader->GetFileScalarType(), VTK_SHORT);
    Affine expected;
    const double s[3] = { 0.8, 1.7, 3.1 };
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
        expected[r][c] = R[r][c] * s[c];
      expected[r][3] = t[r];
    }
    const int dims[3] = { 4, 3, 5 };
    ExpectVoxelsWhereTheMatrixSays(reader->GetOutput(), dims, expected, RasToLps, 1e-3);
  }
}

TEST(VolumeFileReader, NIfTIRescaleIsApplied)
{
  NIfTI n;
  n.SclSlope = 2;
  n.SclInter = -5;
  Write(Temp + "rescaled.nii", n.Bytes());
  auto reader = Read(Temp + "rescaled.nii");
  ASSERT_EQ(reader->GetErrorMessage(), "");
  double range[2];
  reader->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_EQ(range[0], 2 * Code(0, 0, 0) - 5);
  EXPECT_EQ(range[1], 2 * Code(3, 2, 4) - 5);
  n.SclSlope = std::numeric_limits<float>::infinity();
  Write(Temp + "rescale_inf.nii", n.Bytes());
  EXPECT_ERROR(Temp + "rescale_inf.nii", "rescale");
}

// --- MetaImage --------------------------------------------------------------------------------
namespace
{
std::string MetaImageHeader(const std::string& dataFile, const std::string& extra = "")
{
  // Axis 0 along R's first column, and so on: TransformMatrix lists one axis after another.
  const auto R = Rotation();
  std::string tm;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      tm += " " + std::to_string(R[r][c]);
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
         "CompressedData = False\nTransformMatrix =" +
    tm + "\nOffset = 3.5 -2 40\nElementSpacing = 0.5 0.75 2\nDimSize = 4 3 5\nElementType = MET_FLOAT\n" + extra +
    "ElementDataFile = " + dataFile + "\n";
}

std::string FloatCodes()
{
  std::string data;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i)
      {
        const float v = static_cast<float>(Code(i, j, k));
        data.append(reinterpret_cast<const char*>(&v), 4);
      }
  return data;
}

Affine MetaImageAffine()
{
  const auto R = Rotation();
  const double s[3] = { 0.5, 0.75, 2 }, o[3] = { 3.5, -2, 40 };
  Affine a;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
      a[r][c] = R[r][c] * s[c];
    a[r][3] = o[r];
  }
  return a;
}
} // namespace

TEST(VolumeFileReader, MetaImageTransformMatrixIsTheDirection)
{
  Write(Temp + "oblique.mha", MetaImageHeader("LOCAL") + FloatCodes());
  Write(Temp + "oblique.mhd", MetaImageHeader("volume_oblique.raw"));
  Write(Temp + "oblique.raw", FloatCodes());
  for (const char* name : { "oblique.mha", "oblique.mhd" })
  {
    auto reader = Read(Temp + name);
    ASSERT_EQ(reader->GetErrorMessage(), "") << name;
    EXPECT_EQ(reader->GetFormat(), "MetaImage");
    const int dims[3] = { 4, 3, 5 };
    ExpectVoxelsWhereTheMatrixSays(reader->GetOutput(), dims, MetaImageAffine(), Same, 1e-5);
  }
}

// --- VTK XML image data -----------------------------------------------------------------------
TEST(VolumeFileReader, VTIKeepsSpacingOriginAndDirection)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 3, 5);
  image->SetSpacing(0.5, 0.75, 2);
  image->SetOrigin(3.5, -2, 40);
  const auto R = Rotation();
  double d[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      d[3 * r + c] = R[r][c];
  image->SetDirectionMatrix(d);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i)
        image->SetScalarComponentFromDouble(i, j, k, 0, Code(i, j, k));
  const std::string path = Temp + "oblique.vti";
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  auto reader = Read(path);
  ASSERT_EQ(reader->GetErrorMessage(), "");
  EXPECT_EQ(reader->GetFormat(), "VTK XML image");
  const int dims[3] = { 4, 3, 5 };
  ExpectVoxelsWhereTheMatrixSays(reader->GetOutput(), dims, MetaImageAffine(), Same, 1e-5);
}

// --- INR (moved here from ShadeKit::Geometry with vtkShadeKitINRReader) ------------------------
TEST(VolumeFileReader, INRReaderErrors)
{
  const std::string path = Temp + "not_an_image.inr";
  std::ofstream(path) << "#INRIMAGE-4#{\nXDIM=abc\n";
  for (const std::string& file : { std::string("/no/such/image.inr"), path })
  {
    vtkNew<vtkShadeKitINRReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorMessage().rfind(file + ": ", 0), 0u) << reader->GetErrorMessage();
  }
  EXPECT_ERROR(path, "INR header");

  // Headers CGAL's ImageIO would reject after reading its comment lines (it leaks them then) are
  // refused before it sees them: found by the fuzz target.
  const auto inr = [](const std::string& fields)
  {
    std::string header = "#INRIMAGE-4#{\n" + fields + "#a comment\n";
    header += std::string(252 - header.size(), '\n') + "##}\n";
    return header + std::string(12, 'x');
  };
  const std::string good = "XDIM=3\nYDIM=2\nZDIM=2\nVDIM=1\nTYPE=unsigned fixed\nPIXSIZE=8 bits\nCPU=decm\n";
  Write(Temp + "good.inr", inr(good));
  EXPECT_EQ(Read(Temp + "good.inr")->GetErrorMessage(), "");
  Write(Temp + "no_cpu.inr", inr("XDIM=3\nYDIM=2\nZDIM=2\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n"));
  EXPECT_ERROR(Temp + "no_cpu.inr", "CPU");
  Write(Temp + "bad_type.inr", inr("XDIM=3\nYDIM=2\nZDIM=2\nTYPE=complex\nPIXSIZE=8 bits\nCPU=decm\n"));
  EXPECT_ERROR(Temp + "bad_type.inr", "TYPE is 'complex'");
  Write(Temp + "bad_pixsize.inr", inr("XDIM=3\nYDIM=2\nZDIM=2\nTYPE=float\nPIXSIZE=24 bits\nCPU=decm\n"));
  EXPECT_ERROR(Temp + "bad_pixsize.inr", "PIXSIZE");
  std::string inline_end = inr(good);
  inline_end.replace(inline_end.find("\n##}"), 4, "x##}"); // "##}" inside a line ends nothing
  Write(Temp + "inline_end.inr", inline_end);
  EXPECT_ERROR(Temp + "inline_end.inr", "no end");
}

// --- The real volumes -------------------------------------------------------------------------
TEST(VolumeFileReader, ReadsTheRealVolumes)
{
  // skull and liver: docs/lighting.md, section 6; T1: ITK's k-means example (128 x 128 x 62 at
  // 2 x 2 x 3 mm); ch2: the Colin 27 template of MRIcron (181 x 217 x 181 at 1 mm).
  const struct
  {
    const char* File;
    const char* Format;
    int Dimensions[3];
    double Spacing[3];
    int Type;
  } volumes[] = {
    { "cgal/skull_2.9.inr", "INR", { 64, 64, 64 }, { 3.94, 3.94, 3.65 }, VTK_FLOAT },
    { "cgal/liver.inr.gz", "INR", { 438, 353, 165 }, { 0.617, 0.617, 1.333 }, VTK_UNSIGNED_CHAR },
    { "itk/KmeansTest_T1UCharRaw.nii.gz",
      "NIfTI-1",
      { 128, 128, 62 },
      { 2, 2, 3 },
      VTK_SHORT }, // int16, despite its name
    { "mricron/ch2.nii.gz", "NIfTI-1", { 181, 217, 181 }, { 1, 1, 1 }, VTK_UNSIGNED_CHAR },
  };
  for (const auto& v : volumes)
  {
    auto reader = Read(External + v.File);
    ASSERT_EQ(reader->GetErrorMessage(), "") << v.File;
    EXPECT_EQ(reader->GetFormat(), v.Format) << v.File;
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(dims[k], v.Dimensions[k]) << v.File;
      EXPECT_NEAR(image->GetSpacing()[k], v.Spacing[k], 0.01) << v.File;
    }
    EXPECT_EQ(image->GetScalarType(), v.Type) << v.File;
    EXPECT_EQ(reader->GetFileScalarType(), v.Type) << v.File;
    double range[2];
    image->GetPointData()->GetScalars()->GetRange(range);
    EXPECT_LT(range[0], range[1]) << v.File << ": the voxels were read";
    EXPECT_NEAR(std::fabs(image->GetDirectionMatrix()->Determinant()), 1.0, 1e-6) << v.File;
    auto* format = vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("ShadeKitVolumeFormat"));
    ASSERT_NE(format, nullptr) << v.File;
    EXPECT_EQ(format->GetValue(0), v.Format);
  }
}

TEST(VolumeFileReader, AMemoryLimitRefusesARealVolume)
{
  const std::string path = External + "mricron/ch2.nii.gz";
  const std::string error = ErrorOf(path, 1 << 20);
  EXPECT_NE(error.find("more than the limit of 1.0 MiB"), std::string::npos) << error;
}

// --- DICOM ------------------------------------------------------------------------------------
namespace
{
// A CT series of an oblique short image, in HU from -1000. (vtk-dicom 0.8 writes no enhanced
// multi-frame CT or MR, so a multi-frame file is not made here.)
void WriteDICOM(const std::string& folder, const Affine& expected, vtkMatrix4x4* matrix)
{
  (void)expected;
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 3, 5);
  image->SetSpacing(0.7, 0.9, 2.5);
  image->AllocateScalars(VTK_SHORT, 1);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i)
        image->SetScalarComponentFromDouble(i, j, k, 0, Code(i, j, k) + 24); // -1024: HU = Code - 1000
  mkdir(folder.c_str(), 0755);
  vtkNew<vtkDICOMCTGenerator> ct;
  vtkNew<vtkDICOMWriter> writer;
  writer->SetInputData(image);
  writer->SetGenerator(ct);
  writer->SetPatientMatrix(matrix);
  writer->SetMemoryRowOrderToFileNative();
  writer->SetRescaleSlope(1);
  writer->SetRescaleIntercept(-1024);
  writer->SetFilePrefix(folder.c_str());
  writer->SetFilePattern("%s/IM-%04d.dcm");
  writer->Write();
}
} // namespace

TEST(VolumeFileReader, DICOMSeriesPlacesEachVoxelInPatientCoordinates)
{
  const auto R = Rotation();
  vtkNew<vtkMatrix4x4> matrix;
  const double t[3] = { -120.5, 80, 33.3 };
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
      matrix->SetElement(r, c, R[r][c]);
    matrix->SetElement(r, 3, t[r]);
  }
  Affine expected;
  const double s[3] = { 0.7, 0.9, 2.5 };
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
      expected[r][c] = R[r][c] * s[c];
    expected[r][3] = t[r];
  }
  const std::string folder = Temp + "dicom_series";
  WriteDICOM(folder, expected, matrix);
  auto reader = Read(folder);
  ASSERT_EQ(reader->GetErrorMessage(), "");
  EXPECT_EQ(reader->GetFormat(), "DICOM");
  EXPECT_EQ(reader->GetFileScalarType(), VTK_SHORT);
  // Values come back in HU (Code - 1000): the rescale was applied.
  const int fileDims[3] = { 4, 3, 5 };
  ExpectVoxelsWhereTheMatrixSays(reader->GetOutput(), fileDims, expected, Same, 1e-3, -1000);

  // One file of the series alone: one slice, at its place.
  auto slice = Read(folder + "/IM-0003.dcm");
  ASSERT_EQ(slice->GetErrorMessage(), "");
  int dims[3];
  slice->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[2], 1);
  const int zero[3] = { 0, 0, 0 };
  const Vec3 p = PhysicalPoint(slice->GetOutput(), zero);
  for (int r = 0; r < 3; ++r)
    EXPECT_NEAR(p[r], expected[r][2] * 2 + expected[r][3], 1e-3) << r;
}

TEST(VolumeFileReader, PydicomTestFiles)
{
  const std::string dir = std::string(SHADEKIT_PYDICOM_DIR) + "/";
  {
    auto reader = Read(dir + "CT_small.dcm");
    ASSERT_EQ(reader->GetErrorMessage(), "");
    EXPECT_EQ(reader->GetFormat(), "DICOM");
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    EXPECT_EQ(dims[0], 128);
    EXPECT_EQ(dims[1], 128);
    EXPECT_EQ(dims[2], 1);
    EXPECT_EQ(reader->GetFileScalarType(), VTK_SHORT);
    double range[2];
    reader->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
    EXPECT_LT(range[0], range[1]);
  }
  // An RT dose grid: 15 frames placed by GridFrameOffsetVector, which vtk-dicom 0.8 does not
  // read (it returns them as 15 components of one slice): refused, not misread.
  EXPECT_ERROR(dir + "rtdose.dcm", "could not place its frames as slices");
  // pydicom's cut file: its pixel data declares more than the file holds.
  const std::string cut = ErrorOf(dir + "MR_truncated.dcm");
  EXPECT_EQ(cut,
            dir +
              "MR_truncated.dcm: its DICOM element (7FE0,0010) at byte 1488 declares 8192 bytes, but only 8130 "
              "remain in the file (it is corrupt or cut short)");
}

// The length check refuses no file vtk-dicom reads: each of pydicom's files it refuses (cut,
// or without a usable header) vtk-dicom's own reader refuses too.
TEST(VolumeFileReader, DICOMLengthCheckRefusesNoFileVtkDicomReads)
{
  int refused = 0, files = 0;
  for (const std::string& folder :
       { std::string(SHADEKIT_PYDICOM_DIR), std::string(SHADEKIT_PYDICOM_DIR) + "/dicomdirtests" })
  {
    DIR* dir = opendir(folder.c_str());
    ASSERT_NE(dir, nullptr) << folder;
    while (dirent* entry = readdir(dir))
    {
      const std::string path = folder + "/" + entry->d_name;
      struct stat info;
      if (stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode) || !vtkDICOMUtilities::IsDICOMFile(path.c_str()))
        continue;
      ++files;
      std::string problem;
      if (vtkShadeKitVolumeHeader::CheckDICOMLengths(path, problem))
        continue;
      ++refused;
      vtkNew<vtkDICOMReader> reader;
      reader->SetFileName(path.c_str());
      const int display = vtkObject::GetGlobalWarningDisplay();
      vtkObject::GlobalWarningDisplayOff();
      reader->Update();
      vtkObject::SetGlobalWarningDisplay(display);
      EXPECT_NE(reader->GetErrorCode(), 0)
        << entry->d_name << " is read by vtk-dicom, refused by the check: " << problem;
    }
    closedir(dir);
  }
  EXPECT_GT(files, 60);
  EXPECT_GE(refused, 3); // MR_truncated, rtplan_truncated, no_meta at least
}

// --- DICOM element lengths, checked before vtk-dicom allocates them -----------------------------
namespace
{
std::string LE16(unsigned v)
{
  return std::string{ static_cast<char>(v & 0xFF), static_cast<char>(v >> 8) };
}
std::string LE32(std::uint32_t v)
{
  return LE16(v & 0xFFFF) + LE16(v >> 16);
}
std::string BE16(unsigned v)
{
  return std::string{ static_cast<char>(v >> 8), static_cast<char>(v & 0xFF) };
}
const std::uint32_t Undefined = 0xFFFFFFFFu;

// Explicit VR little endian: a short-form element, a long-form one (OB, SQ, UN, ...), an item.
std::string Short(unsigned group, unsigned element, const char* vr, const std::string& value)
{
  return LE16(group) + LE16(element) + vr + LE16(static_cast<unsigned>(value.size())) + value;
}
std::string Long(unsigned group, unsigned element, const char* vr, std::uint32_t length, const std::string& value)
{
  return LE16(group) + LE16(element) + vr + std::string(2, '\0') + LE32(length) + value;
}
std::string Item(std::uint32_t length, const std::string& value)
{
  return LE16(0xFFFE) + LE16(0xE000) + LE32(length) + value;
}
const std::string ItemEnd = LE16(0xFFFE) + LE16(0xE00D) + LE32(0);
const std::string SequenceEnd = LE16(0xFFFE) + LE16(0xE0DD) + LE32(0);

// The preamble and a meta group naming `syntax`.
std::string Preamble(const std::string& syntax)
{
  std::string uid = syntax;
  if (uid.size() % 2)
    uid += '\0';
  return std::string(128, '\0') + "DICM" + Short(0x0002, 0x0010, "UI", uid);
}

std::string CheckLengths(const std::string& name, const std::string& bytes)
{
  Write(Temp + name, bytes);
  std::string problem;
  return vtkShadeKitVolumeHeader::CheckDICOMLengths(Temp + name, problem) ? "" : problem;
}
} // namespace

TEST(VolumeFileReader, DICOMLengthsAreCheckedAgainstTheFile)
{
  const std::string explicitLE = Preamble("1.2.840.10008.1.2.1");
  const std::string patient = Short(0x0010, 0x0010, "PN", "DOE^JANE");
  // A sequence of undefined length holding an item of undefined length and one of defined
  // length; encapsulated pixel data of two fragments: all within the file.
  const std::string nested = Short(0x0008, 0x0100, "SH", "T-D1100 ");
  const std::string sequence =
    Long(0x0008, 0x1140, "SQ", Undefined,
         Item(Undefined, nested + ItemEnd) + Item(static_cast<std::uint32_t>(nested.size()), nested) + SequenceEnd);
  const std::string pixels = Long(0x7FE0, 0x0010, "OB", Undefined, Item(0, "") + Item(4, "\1\2\3\4") + SequenceEnd);
  EXPECT_EQ(CheckLengths("lengths_valid.dcm", explicitLE + patient + sequence + pixels), "");

  // A top-level value past the end, as the fuzzer's 285-byte file that asked for 4 GB.
  EXPECT_EQ(CheckLengths("lengths_huge.dcm", explicitLE + patient + Long(0x0009, 0x0010, "OB", 0xFFFFFFF9u, "x")),
            "its DICOM element (0009,0010) at byte " + std::to_string(explicitLE.size() + patient.size()) +
              " declares 4294967289 bytes, but only 1 remain in the file (it is corrupt or cut short)");
  // A short-form value past the end.
  EXPECT_NE(
    CheckLengths("lengths_short.dcm", explicitLE + LE16(0x0010) + LE16(0x0010) + "PN" + LE16(200) + "AB")
      .find("(0010,0010) at byte " + std::to_string(explicitLE.size()) + " declares 200 bytes, but only 2 remain"),
    std::string::npos);
  // A pixel-data fragment past the end.
  const std::string fragment = Long(0x7FE0, 0x0010, "OB", Undefined, Item(0, "") + Item(1u << 30, "\1\2"));
  EXPECT_NE(CheckLengths("lengths_fragment.dcm", explicitLE + fragment).find("(FFFE,E000)"), std::string::npos);
  // Delimitation items with a length: GDCM allocates it (the fuzzer's JPEG 2000 file ended its
  // fragments with a delimitation declaring 1.8 GB, which GDCM zero-filled twice, in 10 s).
  const std::string longEnd = LE16(0xFFFE) + LE16(0xE0DD) + LE32(0x6D6F0000u);
  const std::string pixelsStart = explicitLE + Long(0x7FE0, 0x0010, "OB", Undefined, "");
  EXPECT_EQ(CheckLengths("lengths_long_sequence_end.dcm", pixelsStart + Item(0, "") + Item(4, "\1\2\3\4") + longEnd),
            "its DICOM delimitation item (FFFE,E0DD) at byte " + std::to_string(pixelsStart.size() + 20) +
              " declares a length of 1835991040 bytes (it must be 0: the file is corrupt)");
  const std::string longItemEnd = LE16(0xFFFE) + LE16(0xE00D) + LE32(16);
  EXPECT_NE(CheckLengths("lengths_long_item_end.dcm",
                         explicitLE +
                           Long(0x0008, 0x1140, "SQ", Undefined,
                                Item(Undefined, nested + longItemEnd) + SequenceEnd + patient + patient))
              .find("delimitation item (FFFE,E00D) at byte " +
                    std::to_string(explicitLE.size() + 12 + 8 + nested.size()) + " declares a length of 16 bytes"),
            std::string::npos);
  // An item longer than the sequence of defined length holding it.
  const std::string inner = Item(100, nested);
  const std::string definedSequence =
    Long(0x0008, 0x1140, "SQ", static_cast<std::uint32_t>(inner.size()), inner) + patient + patient + patient;
  EXPECT_NE(CheckLengths("lengths_item.dcm", explicitLE + definedSequence)
              .find("declares 100 bytes, but only 16 remain in the sequence or item holding it"),
            std::string::npos);
  // Something that is not an item inside a sequence.
  EXPECT_NE(CheckLengths("lengths_not_item.dcm", explicitLE + Long(0x0008, 0x1140, "SQ", Undefined, patient))
              .find("where an item (FFFE,E000) must be"),
            std::string::npos);
  // Sequences nested 40 deep.
  std::string deep = patient;
  for (int level = 0; level < 40; ++level)
    deep = Long(0x0008, 0x1140, "SQ", Undefined, Item(Undefined, deep + ItemEnd) + SequenceEnd);
  EXPECT_NE(CheckLengths("lengths_deep.dcm", explicitLE + deep).find("nested more than 32 deep"), std::string::npos);
  // Implicit VR: a 4-byte length after the tag.
  const std::string implicitLE = Preamble("1.2.840.10008.1.2");
  EXPECT_EQ(CheckLengths("lengths_implicit_ok.dcm", implicitLE + LE16(0x0010) + LE16(0x0010) + LE32(4) + "DOE^"), "");
  EXPECT_NE(CheckLengths("lengths_implicit.dcm", implicitLE + LE16(0x0010) + LE16(0x0010) + LE32(5000) + "DOE^")
              .find("declares 5000 bytes, but only 4 remain"),
            std::string::npos);
  // Big endian: the same bytes that are a short length in little endian.
  const std::string bigEndian = Preamble("1.2.840.10008.1.2.2");
  EXPECT_EQ(CheckLengths("lengths_big_ok.dcm", bigEndian + BE16(0x0010) + BE16(0x0010) + "PN" + BE16(4) + "DOE^"), "");
  EXPECT_NE(CheckLengths("lengths_big.dcm", bigEndian + BE16(0x0010) + BE16(0x0010) + "PN" + LE16(4) + "DOE^")
              .find("declares 1024 bytes"),
            std::string::npos);
  // No preamble, no meta group: the syntax is guessed, the lengths still checked.
  EXPECT_EQ(CheckLengths("lengths_bare_ok.dcm", patient + patient), "");
  EXPECT_NE(CheckLengths("lengths_bare.dcm", patient + Long(0x0009, 0x0010, "OB", 1u << 31, "")).find("declares"),
            std::string::npos);
  // vtk-dicom 0.8 reads a deflated data set as it is, explicit little endian: so is it walked.
  EXPECT_NE(CheckLengths("lengths_deflated.dcm", Preamble("1.2.840.10008.1.2.1.99") + std::string(64, '\xFF'))
              .find("where an item (FFFE,E000) must be"),
            std::string::npos);
  // Headers decoded as vtk-dicom decodes them: in implicit VR a group length is 4 bytes whatever
  // it declares; "DICM" at the start is skipped; a VR that is not text is read as implicit; a
  // text VR that is no VR (vtk-dicom would look it up in its dictionary) is refused.
  EXPECT_EQ(CheckLengths("lengths_group_length.dcm",
                         implicitLE + LE16(0x0010) + LE16(0x0000) + LE32(0xFFFFFF00u) + LE32(12) + LE16(0x0010) +
                           LE16(0x0010) + LE32(4) + "DOE^"),
            "");
  // In an explicit syntax a group length whose VR is not text keeps its declared length.
  EXPECT_NE(CheckLengths("lengths_explicit_group_length.dcm",
                         explicitLE + LE16(0x0009) + LE16(0x0000) + LE32(0x101) + std::string(8, 'x'))
              .find("(0009,0000) at byte 160 declares 257 bytes"),
            std::string::npos);
  EXPECT_EQ(CheckLengths("lengths_dicm_first.dcm",
                         "DICM" + Short(0x0002, 0x0010, "UI", std::string("1.2.840.10008.1.2.1", 20)) + patient),
            "");
  EXPECT_NE(CheckLengths("lengths_dicm_first_huge.dcm", "DICM" + patient + Long(0x0009, 0x0010, "OB", 0xFFFFFF00u, "x"))
              .find("(0009,0010) at byte 20 declares 4294967040 bytes"),
            std::string::npos);
  EXPECT_NE(
    CheckLengths("lengths_binary_vr.dcm",
                 explicitLE + LE16(0x0009) + LE16(0x1000) + std::string("\x01\x02") + LE16(0) + std::string(4, 'x'))
      .find("(0009,1000) at byte 160 declares 513 bytes"),
    std::string::npos);
  EXPECT_NE(CheckLengths("lengths_unknown_vr.dcm", explicitLE + Short(0x0009, 0x1000, "XY", "ab"))
              .find("(0009,1000) at byte 160 has an unknown value representation 'XY'"),
            std::string::npos);
  // A data set ending inside an element's header: GDCM reads into it and asserts (the fuzzer's
  // JPEG 2000 file ended with 7 bytes after its pixel data); a long-form header cut before its
  // length alike; in an item of defined length too.
  const std::string tail = "put.dcm";
  EXPECT_EQ(CheckLengths("lengths_tail.dcm", explicitLE + patient + tail),
            "its DICOM data set ends inside an element's header at byte " +
              std::to_string(explicitLE.size() + patient.size()) + " (7 bytes left: the file is cut short or corrupt)");
  EXPECT_NE(CheckLengths("lengths_long_header_cut.dcm",
                         explicitLE + patient + LE16(0x0009) + LE16(0x0010) + "OB" + std::string(2, '\0') + "ab")
              .find("ends inside an element's header at byte " + std::to_string(explicitLE.size() + patient.size())),
            std::string::npos);
  const std::string cutItem = Item(static_cast<std::uint32_t>(nested.size() + 3), nested + "abc");
  EXPECT_NE(CheckLengths("lengths_item_tail.dcm",
                         explicitLE + Long(0x0008, 0x1140, "SQ", static_cast<std::uint32_t>(cutItem.size()), cutItem))
              .find("ends inside an element's header"),
            std::string::npos);
}

TEST(VolumeFileReader, DICOMValueLargerThanTheFileIsRefusedBeforeVtkDicomReadsIt)
{
  // The fuzzer's input (285 bytes): a NIfTI-like header with "DICM" at byte 128, and an
  // undefined-length value holding no items, for which vtk-dicom allocated 4 GB.
  static const unsigned char fuzzed[] = {
    0x5c, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xb3, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x03, 0x00, 0x03, 0x00, 0x02, 0x76, 0x74, 0x8e, 0x43, 0x6f, 0x6d, 0x70, 0x6f, 0x73, 0x69, 0x74, 0x65,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x00, 0x08, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0xc0, 0x3f, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x20, 0x40, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xb0, 0x43, 0x00, 0x00,
    0x80, 0x3f, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x44, 0x49, 0x43, 0x4d, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x2d, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf9, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x00, 0x03, 0x00, 0x02, 0x76,
    0x74, 0x8e, 0x43, 0x6f, 0x6d, 0x70, 0x6f, 0x73, 0x69, 0x74, 0x65, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x00, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0xc0, 0x3f,
    0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x20, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xb0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x6e,
    0x2b, 0x30, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x0a, 0x0b,
  };
  const std::string bytes(reinterpret_cast<const char*>(fuzzed), sizeof(fuzzed));
  Write(Temp + "dicom_huge_value.nii", bytes);
  EXPECT_ERROR(Temp + "dicom_huge_value.nii", "its DICOM sequence holds (FFFF,00FF) at byte 164 where an item");

  // In a series folder the bad file is named, before vtkDICOMDirectory parses any.
  const std::string folder = Temp + "dicom_bad_member";
  vtkNew<vtkMatrix4x4> identity;
  WriteDICOM(folder, Affine{}, identity);
  Write(folder + "/IM-0009.dcm", Preamble("1.2.840.10008.1.2.1") + Long(0x0009, 0x0010, "OB", 0xFFFFFFF0u, ""));
  EXPECT_ERROR(folder, "IM-0009.dcm (one of the folder's files): its DICOM element (0009,0010) at byte 160 declares");
}

// --- Legal extremes ---------------------------------------------------------------------------
TEST(VolumeFileReader, ConstantAndOneVoxelThickVolumesAreRead)
{
  NIfTI n;
  n.Dims[2] = 1;
  const std::vector<float> constant(4 * 3, 7.0f);
  Write(Temp + "thin_constant.nii", n.Bytes(&constant));
  auto reader = Read(Temp + "thin_constant.nii");
  ASSERT_EQ(reader->GetErrorMessage(), "");
  double range[2];
  reader->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_EQ(range[0], 7.0);
  EXPECT_EQ(range[1], 7.0);

  NIfTI one;
  one.Dims[0] = one.Dims[1] = one.Dims[2] = 1;
  Write(Temp + "one_voxel.nii", one.Bytes());
  EXPECT_EQ(Read(Temp + "one_voxel.nii")->GetErrorMessage(), "");
}

// --- Bad input --------------------------------------------------------------------------------
TEST(VolumeFileReader, BadSpacing)
{
  const float spacings[] = { 0.0f, -1.5f, std::numeric_limits<float>::quiet_NaN(),
                             std::numeric_limits<float>::infinity() };
  int index = 0;
  for (float s : spacings)
  {
    NIfTI n;
    n.PixDim[2] = s;
    const std::string path = Temp + "bad_spacing_" + std::to_string(index++) + ".nii";
    Write(path, n.Bytes());
    EXPECT_ERROR(path, "spacing along y");
  }
  std::string header = MetaImageHeader("LOCAL");
  header.replace(header.find("ElementSpacing = 0.5"), 20, "ElementSpacing = 0.0");
  Write(Temp + "bad_spacing.mha", header + FloatCodes());
  EXPECT_ERROR(Temp + "bad_spacing.mha", "spacing along x");
}

TEST(VolumeFileReader, AbsurdSizesAreRefusedBeforeReading)
{
  NIfTI n;
  n.Dims[0] = n.Dims[1] = n.Dims[2] = 16000; // 16 TB of floats declared in a 352-byte file
  Write(Temp + "huge.nii", n.Bytes().substr(0, 352));
  EXPECT_ERROR(Temp + "huge.nii", "more than the limit");
  NIfTI wide;
  wide.Dims[0] = 30000;
  wide.Dims[1] = wide.Dims[2] = 1;
  Write(Temp + "wide.nii", wide.Bytes());
  EXPECT_ERROR(Temp + "wide.nii", "30000 voxels along x");
  NIfTI negative;
  negative.Dims[1] = -3;
  Write(Temp + "negative_dim.nii", negative.Bytes().substr(0, 400));
  EXPECT_ERROR(Temp + "negative_dim.nii", "dim[2] is -3");
  std::string header = MetaImageHeader("LOCAL");
  header.replace(header.find("DimSize = 4 3 5"), 15, "DimSize = 4 3 5e9");
  Write(Temp + "huge.mha", header);
  EXPECT_ERROR(Temp + "huge.mha", "5000000000 voxels along z");
}

TEST(VolumeFileReader, TruncatedFiles)
{
  NIfTI n;
  const std::string whole = n.Bytes();
  Write(Temp + "truncated.nii", whole.substr(0, whole.size() - 10));
  EXPECT_ERROR(Temp + "truncated.nii", "truncated");
  // .nii.gz: a whole stream of too few voxels, and a stream cut in the middle
  WriteGzip(Temp + "short_data.nii.gz", whole.substr(0, whole.size() - 10));
  EXPECT_ERROR(Temp + "short_data.nii.gz", "truncated");
  WriteGzip(Temp + "whole.nii.gz", whole);
  ASSERT_EQ(Read(Temp + "whole.nii.gz")->GetErrorMessage(), "");
  const std::string gz = Slurp(Temp + "whole.nii.gz");
  Write(Temp + "cut.nii.gz", gz.substr(0, gz.size() / 2 + 20));
  EXPECT_ERROR(Temp + "cut.nii.gz", "cut short");
  // INR: the real skull cut, and the real liver's gzip stream cut
  const std::string skull = Slurp(External + "cgal/skull_2.9.inr");
  ASSERT_GT(skull.size(), 100000u);
  Write(Temp + "truncated.inr", skull.substr(0, skull.size() - 1000));
  EXPECT_ERROR(Temp + "truncated.inr", "truncated");
  const std::string liver = Slurp(External + "cgal/liver.inr.gz");
  Write(Temp + "truncated.inr.gz", liver.substr(0, liver.size() / 2));
  EXPECT_ERROR(Temp + "truncated.inr.gz", "cut short");
  // MetaImage: fewer bytes than DimSize says; a compressed one cut short
  Write(Temp + "truncated.mha", MetaImageHeader("LOCAL") + FloatCodes().substr(0, 100));
  EXPECT_ERROR(Temp + "truncated.mha", "truncated");
  vtkNew<vtkImageData> image;
  image->SetDimensions(40, 30, 20);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* values = static_cast<float*>(image->GetScalarPointer());
  for (int v = 0; v < 40 * 30 * 20; ++v)
    values[v] = static_cast<float>(std::sin(v * 0.37) * 1000);
  vtkNew<vtkMetaImageWriter> mha;
  mha->SetInputData(image);
  mha->SetFileName((Temp + "compressed.mha").c_str());
  mha->SetCompression(true);
  mha->Write();
  ASSERT_EQ(Read(Temp + "compressed.mha")->GetErrorMessage(), "");
  const std::string compressed = Slurp(Temp + "compressed.mha");
  Write(Temp + "compressed_cut.mha", compressed.substr(0, compressed.size() * 2 / 3));
  EXPECT_ERROR(Temp + "compressed_cut.mha", "zlib-compressed data is corrupt or cut short");
  // .vti with its appended data cut
  vtkNew<vtkXMLImageDataWriter> vti;
  vti->SetInputData(image);
  vti->SetFileName((Temp + "whole.vti").c_str());
  vti->Write();
  ASSERT_EQ(Read(Temp + "whole.vti")->GetErrorMessage(), "");
  const std::string xml = Slurp(Temp + "whole.vti");
  Write(Temp + "cut.vti", xml.substr(0, xml.size() * 2 / 3));
  EXPECT_ERROR(Temp + "cut.vti", "Error reading extent");
  // DICOM: a written slice cut in half
  const std::string folder = Temp + "dicom_cut";
  vtkNew<vtkMatrix4x4> identity;
  WriteDICOM(folder, Affine{}, identity);
  const std::string slice = Slurp(folder + "/IM-0001.dcm");
  Write(folder + "/IM-0001.dcm", slice.substr(0, slice.size() / 2));
  ErrorOf(folder + "/IM-0001.dcm");
  EXPECT_ERROR(folder, "IM-0001.dcm (one of the folder's files): its DICOM data set ends inside an element's header");
}

TEST(VolumeFileReader, NIfTIVoxelTypesAreChecked)
{
  // Found by the fuzz target: a datatype VTK's reader does not know crashed it.
  NIfTI unknown;
  unknown.Datatype = 10;
  unknown.Bitpix = 8;
  Write(Temp + "datatype_10.nii", unknown.Bytes());
  EXPECT_ERROR(Temp + "datatype_10.nii", "datatype 10 is not supported");
  NIfTI mismatch;
  mismatch.Bitpix = 16; // float32 declared with 16 bits
  Write(Temp + "bitpix_mismatch.nii", mismatch.Bytes());
  EXPECT_ERROR(Temp + "bitpix_mismatch.nii", "bitpix 16 does not match its datatype 16");
}

TEST(VolumeFileReader, NaNVoxelsAreCounted)
{
  NIfTI n;
  std::vector<float> values(4 * 3 * 5, 1.0f);
  values[7] = std::numeric_limits<float>::quiet_NaN();
  values[20] = std::numeric_limits<float>::infinity();
  values[59] = -std::numeric_limits<float>::infinity();
  Write(Temp + "nan.nii", n.Bytes(&values));
  EXPECT_ERROR(Temp + "nan.nii", "3 of its 60 voxel values are NaN or infinite (the first at voxel 3, 1, 0)");
}

TEST(VolumeFileReader, NotVolumes)
{
  EXPECT_ERROR(Temp + "no_such_file.nii", "no_such_file.nii");
  Write(Temp + "text.nii", "this is not a volume at all, but it is long enough to be looked at");
  EXPECT_ERROR(Temp + "text.nii", "NIfTI");
  Write(Temp + "text.xyz", "nothing");
  EXPECT_ERROR(Temp + "text.xyz", "not a volume format");
  Write(Temp + "empty.nii", "");
  EXPECT_ERROR(Temp + "empty.nii", "NIfTI");
  const std::string empty = Temp + "empty_folder";
  mkdir(empty.c_str(), 0755);
  EXPECT_ERROR(empty, "no DICOM image series");
  // A MetaImage data file outside the header's folder is not followed.
  Write(Temp + "escape.mhd", MetaImageHeader("../../etc/passwd"));
  EXPECT_ERROR(Temp + "escape.mhd", "ElementDataFile");
  Write(Temp + "missing_raw.mhd", MetaImageHeader("volume_no_such.raw"));
  EXPECT_ERROR(Temp + "missing_raw.mhd", "data file");
  NIfTI two;
  std::string pair = two.Bytes();
  std::memcpy(&pair[344], "ni1\0", 4);
  Write(Temp + "pair.nii", pair);
  EXPECT_ERROR(Temp + "pair.nii", ".hdr/.img");
  EXPECT_ERROR("/dev/zero", "/dev/zero");
}

TEST(VolumeFileReader, FormatByContentNotExtension)
{
  // A NIfTI file named .dat, and a MetaImage named .img, are read by what they hold.
  NIfTI n = ObliqueSForm(1);
  Write(Temp + "renamed.dat", n.Bytes());
  auto reader = Read(Temp + "renamed.dat");
  ASSERT_EQ(reader->GetErrorMessage(), "");
  EXPECT_EQ(reader->GetFormat(), "NIfTI-1");
  EXPECT_EQ(vtkShadeKitVolumeHeader::FromExtension("a/b.NII.GZ"), vtkShadeKitVolumeHeader::NIfTI);
  EXPECT_EQ(vtkShadeKitVolumeHeader::FromExtension("a/b.inr.gz"), vtkShadeKitVolumeHeader::INR);
  EXPECT_EQ(vtkShadeKitVolumeHeader::FromExtension("a/b.gz"), vtkShadeKitVolumeHeader::Unknown);
}
