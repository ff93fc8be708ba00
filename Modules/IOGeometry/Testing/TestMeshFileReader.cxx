// vtkShadeKitMeshFileReader and vtkShadeKitOFFReader: every format of Data/Meshes, and every kind of bad input.
#include "vtkShadeKitMeshFileReader.h"
#include "vtkShadeKitOFFReader.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSphereSource.h"
#include "vtkTextureMapToSphere.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
std::string Mesh(const std::string& name)
{
  return std::string(SHADEKIT_DATA_DIR) + "/Meshes/" + name;
}

std::string Temp(const std::string& name)
{
  return std::string(SHADEKIT_TEST_TEMP_DIR) + "/" + std::to_string(getpid()) + "-" + name;
}

std::string WriteText(const std::string& name, const std::string& text)
{
  const std::string path = Temp(name);
  std::ofstream(path) << text;
  return path;
}

// Reads `file`; expects failure with an error that names the file and contains `words`.
void ExpectError(const std::string& file, const std::string& words)
{
  vtkNew<vtkShadeKitMeshFileReader> reader;
  reader->SetFileName(file);
  EXPECT_FALSE(reader->Read()) << file;
  EXPECT_EQ(reader->GetOutput(), nullptr);
  EXPECT_NE(reader->GetErrorMessage().find(file), std::string::npos) << reader->GetErrorMessage();
  EXPECT_NE(reader->GetErrorMessage().find(words), std::string::npos) << reader->GetErrorMessage();
}
} // namespace

struct FormatCase
{
  const char* File;
  vtkIdType Points;
  vtkIdType Faces;
  bool HasNormals;
};

class MeshFormats : public ::testing::TestWithParam<FormatCase>
{
};

TEST_P(MeshFormats, ReadsPointsFacesAndNormals)
{
  const FormatCase c = GetParam();
  vtkNew<vtkShadeKitMeshFileReader> reader;
  reader->SetFileName(Mesh(c.File));
  ASSERT_TRUE(reader->Read()) << reader->GetErrorMessage();
  vtkPolyData* mesh = reader->GetOutput();
  EXPECT_EQ(mesh->GetNumberOfPoints(), c.Points);
  EXPECT_EQ(mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips(), c.Faces);
  EXPECT_EQ(mesh->GetPointData()->GetNormals() != nullptr, c.HasNormals);
  // Every shape is centred on the origin with a radius of about 1 (0.87 for the cube's corners).
  double bounds[6];
  mesh->GetBounds(bounds);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(bounds[2 * i] + bounds[2 * i + 1], 0.0, 1e-5) << c.File;
    EXPECT_GT(bounds[2 * i + 1], 0.45) << c.File;
  }
}

INSTANTIATE_TEST_SUITE_P(
  DataMeshes, MeshFormats,
  ::testing::Values(FormatCase{ "icosphere.obj", 162, 320, true }, FormatCase{ "icosphere.vtp", 162, 320, true },
                    FormatCase{ "icosphere.vtk", 42, 80, false }, FormatCase{ "icosphere.ply", 42, 80, false },
                    FormatCase{ "icosahedron.stl", 12, 20, false }, FormatCase{ "cube.off", 8, 6, false },
                    FormatCase{ "icosphere.gltf", 42, 80, false }),
  [](const ::testing::TestParamInfo<FormatCase>& param)
  {
    std::string name = param.param.File;
    for (char& ch : name)
    {
      ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    }
    return name;
  });

TEST(MeshFileReader, TakesTheUsedMaterialFromTheMtl)
{
  vtkNew<vtkShadeKitMeshFileReader> reader;
  reader->SetFileName(Mesh("icosphere.obj"));
  ASSERT_TRUE(reader->Read()) << reader->GetErrorMessage();
  const auto& m = reader->GetMaterial();
  ASSERT_TRUE(m.Present);
  EXPECT_EQ(m.Name, "copper"); // `usemtl copper`, not the first material of the library
  EXPECT_DOUBLE_EQ(m.Diffuse[0], 0.70);
  EXPECT_DOUBLE_EQ(m.Ambient[2], 0.02);
  EXPECT_DOUBLE_EQ(m.Specular[1], 0.14);
  EXPECT_DOUBLE_EQ(m.Shininess, 12.8);
  EXPECT_TRUE(m.HasOpacity);
  EXPECT_DOUBLE_EQ(m.Opacity, 1.0);
}

TEST(MeshFileReader, KnowsItsExtensions)
{
  for (const char* name : { "a.vtp", "b.VTK", "c.stl", "d.ply", "e.obj", "f.off", "g.gltf", "h.GLB" })
  {
    EXPECT_TRUE(vtkShadeKitMeshFileReader::IsMeshFileName(name)) << name;
  }
  for (const char* name : { "scene.json", "image.png", "noextension", "dir.obj/file" })
  {
    EXPECT_FALSE(vtkShadeKitMeshFileReader::IsMeshFileName(name)) << name;
  }
}

TEST(MeshFileReader, MissingFile)
{
  ExpectError(Temp("does-not-exist.obj"), "No such file");
}

TEST(MeshFileReader, UnknownExtension)
{
  ExpectError(WriteText("mesh.xyz", "1 2 3\n"), "unknown mesh format");
}

TEST(MeshFileReader, DirectoryIsNotAMesh)
{
  const std::string dir = Temp("folder.obj");
  mkdir(dir.c_str(), 0755);
  ExpectError(dir, "not a regular file");
}

TEST(MeshFileReader, CorruptStl)
{
  ExpectError(WriteText("corrupt.stl", "solid x\n facet normal 0 0 1\n garbage here\n"), "");
}

TEST(MeshFileReader, EmptyMesh)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkPoints> points;
  empty->SetPoints(points);
  const std::string path = Temp("empty.vtp");
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(empty);
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  ExpectError(path, "empty");
}

TEST(MeshFileReader, NaNCoordinates)
{
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, std::numeric_limits<double>::quiet_NaN(), 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> triangles;
  const vtkIdType ids[3] = { 0, 1, 2 };
  triangles->InsertNextCell(3, ids);
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  const std::string path = Temp("nan.vtp");
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  ExpectError(path, "vertex 1 has a NaN");
}

TEST(MeshFileReader, PointsWithoutFaces)
{
  ExpectError(WriteText("points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no faces");
}

TEST(MeshFileReader, MissingMaterialLibrary)
{
  ExpectError(WriteText("nomtl.obj", "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "missing.mtl");
}

TEST(MeshFileReader, MaterialNotInLibrary)
{
  const std::string mtl = Temp("lib.mtl");
  std::ofstream(mtl) << "newmtl red\nKd 1 0 0\n";
  const std::string objName = mtl.substr(mtl.find_last_of('/') + 1);
  ExpectError(WriteText("wrongmtl.obj", "mtllib " + objName + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl blue\nf 1 2 3\n"),
              "material 'blue'");
}

TEST(OFFReader, ReportsTheLineOfAMalformedVertex)
{
  const std::string path = WriteText("bad-vertex.off", "OFF\n# comment\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n");
  vtkNew<vtkShadeKitOFFReader> reader;
  reader->SetFileName(path.c_str());
  reader->GlobalWarningDisplayOff();
  reader->Update();
  EXPECT_NE(reader->GetErrorMessage().find(path + ":5:"), std::string::npos) << reader->GetErrorMessage();
  EXPECT_NE(reader->GetErrorMessage().find("vertex 1"), std::string::npos);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(OFFReader, RejectsAnIndexOutOfRange)
{
  const std::string path = WriteText("bad-index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  ExpectError(path, "refers to vertex 7");
}

TEST(OFFReader, RejectsTruncatedFiles)
{
  ExpectError(WriteText("short.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n"), "ends after 2 of 4 vertices");
  ExpectError(WriteText("noheader.off", "3 1 0\n0 0 0\n"), "not an OFF file");
}

TEST(OFFReader, ReadsNormalsOfNOFF)
{
  const std::string path = WriteText("normals.off", "NOFF 3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  vtkNew<vtkShadeKitOFFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_TRUE(reader->GetErrorMessage().empty()) << reader->GetErrorMessage();
  ASSERT_NE(reader->GetOutput()->GetPointData()->GetNormals(), nullptr);
  EXPECT_DOUBLE_EQ(reader->GetOutput()->GetPointData()->GetNormals()->GetComponent(2, 2), 1.0);
}

// --- VTK's own writers, every mode they have, read back by ShadeKit's readers ------------------
namespace
{
// A small closed mesh with normals and texture coordinates, as VTK's sources make it.
vtkSmartPointer<vtkPolyData> SourceMesh()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(9);
  sphere->SetPhiResolution(7);
  vtkNew<vtkTextureMapToSphere> map;
  map->SetInputConnection(sphere->GetOutputPort());
  map->Update();
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(map->GetOutput());
  return mesh;
}

void ExpectSameMesh(vtkPolyData* read, vtkPolyData* written, const std::string& what)
{
  ASSERT_NE(read, nullptr) << what;
  ASSERT_EQ(read->GetNumberOfPoints(), written->GetNumberOfPoints()) << what;
  ASSERT_EQ(read->GetNumberOfPolys(), written->GetNumberOfPolys()) << what;
  for (vtkIdType i = 0; i < written->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    read->GetPoint(i, a);
    written->GetPoint(i, b);
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_NEAR(a[k], b[k], 1e-6) << what << " point " << i; // ASCII files round to 6 digits
    }
  }
  vtkIdType na = 0, nb = 0;
  const vtkIdType *ia = nullptr, *ib = nullptr;
  read->GetPolys()->InitTraversal();
  written->GetPolys()->InitTraversal();
  while (written->GetPolys()->GetNextCell(nb, ib))
  {
    ASSERT_TRUE(read->GetPolys()->GetNextCell(na, ia)) << what;
    ASSERT_EQ(na, nb) << what;
    for (vtkIdType k = 0; k < na; ++k)
    {
      ASSERT_EQ(ia[k], ib[k]) << what;
    }
  }
  ASSERT_NE(read->GetPointData()->GetNormals(), nullptr) << what;
  EXPECT_NEAR(read->GetPointData()->GetNormals()->GetComponent(5, 1),
              written->GetPointData()->GetNormals()->GetComponent(5, 1), 1e-6)
    << what;
  ASSERT_NE(read->GetPointData()->GetTCoords(), nullptr) << what;
  EXPECT_NEAR(read->GetPointData()->GetTCoords()->GetComponent(7, 0),
              written->GetPointData()->GetTCoords()->GetComponent(7, 0), 1e-6)
    << what;
}
} // namespace

TEST(VTPReader, ReadsEveryEncodingVTKWrites)
{
  auto mesh = SourceMesh();
  int cases = 0;
  for (int mode : { vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended })
  {
    for (int compressor : { vtkXMLWriter::NONE, vtkXMLWriter::ZLIB, vtkXMLWriter::LZ4, vtkXMLWriter::LZMA })
    {
      for (int header : { vtkXMLWriter::UInt32, vtkXMLWriter::UInt64 })
      {
        for (int base64 : { 0, 1 })
        {
          for (int bigEndian : { 0, 1 })
          {
            if ((mode != vtkXMLWriter::Appended && base64) || (mode == vtkXMLWriter::Ascii && compressor != 0))
            {
              continue;
            }
            const std::string what = "mode " + std::to_string(mode) + " compressor " + std::to_string(compressor) +
              " header " + std::to_string(header) + " base64 " + std::to_string(base64) + " big " +
              std::to_string(bigEndian);
            const std::string path = Temp("modes.vtp");
            vtkNew<vtkXMLPolyDataWriter> writer;
            writer->SetInputData(mesh);
            writer->SetFileName(path.c_str());
            writer->SetDataMode(mode);
            writer->SetCompressorType(compressor);
            writer->SetHeaderType(header);
            writer->SetEncodeAppendedData(base64);
            writer->SetByteOrder(bigEndian ? vtkXMLWriter::BigEndian : vtkXMLWriter::LittleEndian);
            writer->SetBlockSize(96); // several compressed blocks per array
            // LZMA at its default level 5 sets up a 16 MiB dictionary per block: under AddressSanitizer
            // that made this test 45 s. Level 1 (1 MiB) is the same format to read.
            writer->SetCompressionLevel(1);
            ASSERT_EQ(writer->Write(), 1) << what;
            vtkNew<vtkShadeKitMeshFileReader> reader;
            reader->SetFileName(path);
            ASSERT_TRUE(reader->Read()) << what << ": " << reader->GetErrorMessage();
            ExpectSameMesh(reader->GetOutput(), mesh, what);
            ++cases;
          }
        }
      }
    }
  }
  EXPECT_EQ(cases, 4 + 16 + 32); // ascii; binary x 4 compressors; appended x 4 x raw or base64
}

TEST(LegacyVTKReader, ReadsWhatVTKWrites)
{
  auto mesh = SourceMesh();
  for (int binary : { 0, 1 })
  {
    const std::string path = Temp("legacy.vtk");
    vtkNew<vtkPolyDataWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileName(path.c_str());
    writer->SetFileType(binary ? VTK_BINARY : VTK_ASCII);
    ASSERT_EQ(writer->Write(), 1);
    vtkNew<vtkShadeKitMeshFileReader> reader;
    reader->SetFileName(path);
    ASSERT_TRUE(reader->Read()) << (binary ? "binary: " : "ascii: ") << reader->GetErrorMessage();
    ExpectSameMesh(reader->GetOutput(), mesh, binary ? "binary" : "ascii");
  }
}

TEST(LegacyVTKReader, ReducesAnUnstructuredGridToItsSurface)
{
  // Two tetrahedra sharing a face: a surface of 6 triangles.
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (const auto& p : { std::array<double, 3>{ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 1 } })
  {
    points->InsertNextPoint(p.data());
  }
  grid->SetPoints(points);
  const vtkIdType a[4] = { 0, 1, 2, 3 }, b[4] = { 1, 2, 3, 4 };
  grid->InsertNextCell(VTK_TETRA, 4, a);
  grid->InsertNextCell(VTK_TETRA, 4, b);
  for (int binary : { 0, 1 })
  {
    const std::string path = Temp("grid.vtk");
    vtkNew<vtkUnstructuredGridWriter> writer;
    writer->SetInputData(grid);
    writer->SetFileName(path.c_str());
    writer->SetFileType(binary ? VTK_BINARY : VTK_ASCII);
    ASSERT_EQ(writer->Write(), 1);
    vtkNew<vtkShadeKitMeshFileReader> reader;
    reader->SetFileName(path);
    ASSERT_TRUE(reader->Read()) << reader->GetErrorMessage();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 6);
  }
  // A tetrahedron with three points is refused before VTK's surface filter sees it.
  ExpectError(WriteText("badtet.vtk",
                        "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                        "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n10\n"),
              "cell 0 of type 10 has 3 points (expected 4)");
}

TEST(PLYReader, ReadsTextureCoordinatesUnderEachCommonName)
{
  for (const auto& [u, v] :
       { std::make_pair("u", "v"), std::make_pair("s", "t"), std::make_pair("texture_u", "texture_v") })
  {
    const std::string path =
      WriteText(std::string("uv-") + u + ".ply",
                std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nproperty float ") +
                  u + "\nproperty float " + v +
                  "\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                  "0 0 0 0 0\n1 0 0 1 0.25\n0 1 0 0.5 1\n3 0 1 2\n");
    vtkNew<vtkShadeKitMeshFileReader> reader;
    reader->SetFileName(path);
    ASSERT_TRUE(reader->Read()) << reader->GetErrorMessage();
    vtkDataArray* t = reader->GetOutput()->GetPointData()->GetTCoords();
    ASSERT_NE(t, nullptr) << u;
    EXPECT_DOUBLE_EQ(t->GetComponent(1, 1), 0.25) << u;
    EXPECT_DOUBLE_EQ(t->GetComponent(2, 0), 0.5) << u;
  }
}

TEST(PLYReader, ReadsVertexColoursAndAlphaAsBytes)
{
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  // Bytes with alpha: as they are.
  std::string path = WriteText("rgba.ply",
                               header +
                                 "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                                 "property uchar alpha\n" +
                                 face + "0 0 0 255 0 0 128\n1 0 0 0 255 0 64\n0 1 0 0 0 255 255\n3 0 1 2\n");
  vtkNew<vtkShadeKitMeshFileReader> reader;
  reader->SetFileName(path);
  ASSERT_TRUE(reader->Read()) << reader->GetErrorMessage();
  vtkDataArray* c = reader->GetOutput()->GetPointData()->GetScalars();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->GetDataType(), VTK_UNSIGNED_CHAR);
  ASSERT_EQ(c->GetNumberOfComponents(), 4);
  EXPECT_EQ(c->GetComponent(0, 0), 255);
  EXPECT_EQ(c->GetComponent(0, 3), 128);
  EXPECT_EQ(c->GetComponent(1, 3), 64);
  EXPECT_EQ(c->GetComponent(2, 2), 255);
  // Floats from 0 to 1, without alpha: scaled to bytes, three components.
  path = WriteText("rgb-float.ply",
                   header + "property float red\nproperty float green\nproperty float blue\n" + face +
                     "0 0 0 1 0.5 0\n1 0 0 0 0 0\n0 1 0 0 0 1\n3 0 1 2\n");
  reader->SetFileName(path);
  ASSERT_TRUE(reader->Read()) << reader->GetErrorMessage();
  c = reader->GetOutput()->GetPointData()->GetScalars();
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->GetNumberOfComponents(), 3);
  EXPECT_EQ(c->GetComponent(0, 1), 128);
  // Out of range, and NaN: refused, naming the vertex.
  path = WriteText("alpha-300.ply",
                   header +
                     "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                     "property ushort alpha\n" +
                     face + "0 0 0 1 1 1 300\n1 0 0 0 0 0 0\n0 1 0 0 0 0 0\n3 0 1 2\n");
  reader->SetFileName(path);
  EXPECT_FALSE(reader->Read());
  EXPECT_NE(reader->GetErrorMessage().find("vertex 0's alpha is 300 (line 14), outside 0 to 255"), std::string::npos)
    << reader->GetErrorMessage();
  path = WriteText("red-nan.ply",
                   header + "property float red\nproperty float green\nproperty float blue\n" + face +
                     "0 0 0 nan 0 0\n1 0 0 0 0 0\n0 1 0 0 0 0\n3 0 1 2\n");
  reader->SetFileName(path);
  EXPECT_FALSE(reader->Read());
  EXPECT_NE(reader->GetErrorMessage().find("vertex 0"), std::string::npos) << reader->GetErrorMessage();
}

TEST(MeshFileReader, FindsTheTextureAnOBJsMaterialOrAGLTFsMaterialNames)
{
  for (const char* name : { "textured_quad.obj", "textured_quad.gltf" })
  {
    vtkNew<vtkShadeKitMeshFileReader> reader;
    reader->SetFileName(std::string(SHADEKIT_DATA_DIR) + "/Meshes/" + name);
    ASSERT_TRUE(reader->Read()) << reader->GetErrorMessage();
    const std::string map = reader->GetMaterial().DiffuseMap;
    EXPECT_EQ(map.substr(map.find_last_of('/') + 1), "textured_quad.png") << name;
    EXPECT_NE(reader->GetOutput()->GetPointData()->GetTCoords(), nullptr) << name;
  }
}

TEST(MeshFileReader, AMissingOrEscapingTextureIsAnError)
{
  const std::string mtl = Temp("maps.mtl");
  std::ofstream(mtl) << "newmtl m\nmap_Kd -clamp on no_such.png\n";
  const std::string library = mtl.substr(mtl.find_last_of('/') + 1);
  ExpectError(WriteText("missing-map.obj", "mtllib " + library + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n"),
              "map_Kd 'no_such.png': ");
  const std::string escaping = Temp("escape.mtl");
  std::ofstream(escaping) << "newmtl m\nmap_Kd ../../../../../../etc/passwd\n";
  ExpectError(WriteText("escape-map.obj",
                        "mtllib " + escaping.substr(escaping.find_last_of('/') + 1) +
                          "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n"),
              "refused");
}
