#include "vtkShadeKitVolumeFileReader.h"

#include "vtkShadeKitAlgorithmErrors.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageHeader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkShadeKitINRReader.h"
#include "vtkShadeKitInputFile.h"
#include "vtkShadeKitPathPolicy.h"
#include "vtkShadeKitStderrCapture.h"
#include "vtkShadeKitVolumeHeader.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkVariant.h"
#include "vtkXMLImageDataReader.h"

#include "vtkDICOMDictHash.h"
#include "vtkDICOMDirectory.h"
#include "vtkDICOMMetaData.h"
#include "vtkDICOMReader.h"
#include "vtkDICOMUtilities.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <new>
#include <set>
#include <sstream>
#include <vector>

#include <csignal>
#include <cstdio>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

vtkStandardNewMacro(vtkShadeKitVolumeFileReader);

namespace
{
using Header = vtkShadeKitVolumeHeader;

std::string Number(double value)
{
  std::ostringstream text;
  text.imbue(std::locale::classic());
  text << value;
  return text.str();
}

bool IsFolder(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

std::uint64_t FileSize(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 ? static_cast<std::uint64_t>(info.st_size) : 0;
}

// Runs `reader`'s information pass and checks its declared extent against the limits before
// the data pass allocates anything.
bool RunReader(vtkAlgorithm* reader, std::uint64_t memoryLimit, vtkSmartPointer<vtkImageData>& image,
               std::string& problem)
{
  vtkShadeKitAlgorithmErrors errors;
  errors.Watch(reader);
  vtkShadeKitStderrCapture quiet; // MetaIO, GDCM and CGAL print their own complaints
  reader->UpdateInformation();
  if (!errors.First().empty())
  {
    problem = errors.First();
    return false;
  }
  vtkInformation* info = reader->GetOutputInformation(0);
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  std::uint64_t bytes = 1;
  for (int k = 0; k < 3; ++k)
  {
    const std::int64_t size = std::int64_t(extent[2 * k + 1]) - extent[2 * k] + 1;
    if (size < 1)
    {
      problem = "it holds no voxels";
      return false;
    }
    if (static_cast<std::uint64_t>(size) > vtkShadeKitVolumeFileReader::MaximumDimension)
    {
      problem = "its size along " + std::string(1, "xyz"[k]) + " is " + std::to_string(size) + " voxels (at most " +
        std::to_string(vtkShadeKitVolumeFileReader::MaximumDimension) + ")";
      return false;
    }
    bytes *= static_cast<std::uint64_t>(size);
  }
  vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(info, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                                                     vtkDataSetAttributes::SCALARS);
  if (scalars)
  {
    const int type =
      scalars->Has(vtkDataObject::FIELD_ARRAY_TYPE()) ? scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE()) : VTK_DOUBLE;
    const int components = scalars->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS())
      ? scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS())
      : 1;
    bytes *= static_cast<std::uint64_t>(std::max(1, vtkDataArray::GetDataTypeSize(type))) *
      static_cast<std::uint64_t>(std::max(1, components));
  }
  if (bytes > memoryLimit)
  {
    problem = "its voxels would take " + vtkShadeKitInputFile::DescribeSize(bytes) + ", more than the limit of " +
      vtkShadeKitInputFile::DescribeSize(memoryLimit);
    return false;
  }
  reader->Update();
  if (!errors.First().empty())
  {
    problem = errors.First();
    return false;
  }
  vtkImageData* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!output || !output->GetPointData()->GetScalars())
  {
    problem = "the reader returned no voxels";
    return false;
  }
  image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(output);
  image->SetDirectionMatrix(output->GetDirectionMatrix());
  return true;
}

// `matrix` maps VTK's data coordinates (origin + index x spacing) of `image` to patient
// coordinates (RAS when `ras`, made LPS here). The image is given the origin, spacing and
// direction that map each voxel straight to the same patient point.
bool ApplyPatientMatrix(vtkImageData* image, vtkMatrix4x4* matrix, bool ras, std::string& problem)
{
  const double flip[3] = { ras ? -1.0 : 1.0, ras ? -1.0 : 1.0, 1.0 };
  double a[3][3], t[3], origin[3], spacing[3], o[3], direction[9];
  image->GetOrigin(o);
  image->GetSpacing(spacing);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      a[r][c] = flip[r] * matrix->GetElement(r, c);
    }
    t[r] = flip[r] * matrix->GetElement(r, 3);
  }
  for (int r = 0; r < 3; ++r)
  {
    origin[r] = t[r] + a[r][0] * o[0] + a[r][1] * o[1] + a[r][2] * o[2];
  }
  for (int c = 0; c < 3; ++c)
  {
    const double length = std::sqrt(a[0][c] * a[0][c] + a[1][c] * a[1][c] + a[2][c] * a[2][c]);
    if (!(length > 0.0) || !std::isfinite(length))
    {
      problem =
        "its orientation matrix is degenerate (column " + std::to_string(c) + " has length " + Number(length) + ")";
      return false;
    }
    spacing[c] *= length;
    for (int r = 0; r < 3; ++r)
    {
      direction[3 * r + c] = a[r][c] / length;
    }
  }
  image->SetOrigin(origin);
  image->SetSpacing(spacing);
  image->SetDirectionMatrix(direction);
  return true;
}

// NIfTI's scl_slope and scl_inter (a slope of 0 means none): the voxels become the values they
// stand for, as floats (doubles for 32-bit and wider integers), like DICOM's rescale.
bool ApplyNIfTIRescale(vtkImageData* image, double slope, double intercept, std::string& problem)
{
  if (slope == 0.0 || (slope == 1.0 && intercept == 0.0))
  {
    return true;
  }
  if (!std::isfinite(slope) || !std::isfinite(intercept))
  {
    problem = "its NIfTI rescale (scl_slope " + Number(slope) + ", scl_inter " + Number(intercept) + ") is not finite";
    return false;
  }
  vtkDataArray* in = image->GetPointData()->GetScalars();
  const int type = in->GetDataTypeSize() <= 2 || in->GetDataType() == VTK_FLOAT ? VTK_FLOAT : VTK_DOUBLE;
  vtkSmartPointer<vtkDataArray> out = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
  out->SetNumberOfComponents(in->GetNumberOfComponents());
  out->SetNumberOfTuples(in->GetNumberOfTuples());
  out->SetName(in->GetName());
  const vtkIdType values = in->GetNumberOfValues();
  for (vtkIdType v = 0; v < values; ++v)
  {
    out->SetVariantValue(v, vtkVariant(in->GetVariantValue(v).ToDouble() * slope + intercept));
  }
  image->GetPointData()->SetScalars(out);
  return true;
}

// The sizes of NIfTI, INR and MetaImage headers against the limits and the file's length.
bool CheckDeclaredSizes(const std::string& path, const Header::Sizes& sizes, bool gzip, std::uint64_t memoryLimit,
                        std::string& problem)
{
  for (int k = 0; k < 3; ++k)
  {
    if (sizes.Dimensions[k] > vtkShadeKitVolumeFileReader::MaximumDimension)
    {
      problem = "its header declares " + std::to_string(sizes.Dimensions[k]) + " voxels along " +
        std::string(1, "xyz"[k]) + " (at most " + std::to_string(vtkShadeKitVolumeFileReader::MaximumDimension) + ")";
      return false;
    }
  }
  std::uint64_t bytes = 0;
  if (!sizes.DataBytes(bytes) || bytes > memoryLimit)
  {
    problem = "its header declares " + std::to_string(sizes.Dimensions[0]) + " x " +
      std::to_string(sizes.Dimensions[1]) + " x " + std::to_string(sizes.Dimensions[2]) + " voxels of " +
      std::to_string(sizes.Components * sizes.ComponentBytes) + " bytes, more than the limit of " +
      vtkShadeKitInputFile::DescribeSize(memoryLimit);
    return false;
  }
  const std::uint64_t needed = sizes.DataOffset + bytes;
  std::uint64_t have = 0;
  if (sizes.Compressed)
  {
    // MetaImage's zlib data: VTK 9.1's reader leaves what a cut stream lacks as it was.
    if (!Header::ZlibLength(path, sizes.DataOffset, bytes, have, problem))
    {
      return false;
    }
    have += sizes.DataOffset;
  }
  else if (gzip)
  {
    if (!Header::GzipLength(path, needed, have, problem))
    {
      return false;
    }
  }
  else
  {
    have = FileSize(path);
  }
  if (have < needed)
  {
    problem = "it is truncated: its header declares " + std::to_string(bytes) + " bytes of voxels from byte " +
      std::to_string(sizes.DataOffset) + ", but " + (gzip ? "the decompressed stream has " : "the file has ") +
      std::to_string(have) + " bytes";
    return false;
  }
  return true;
}

std::string FolderOf(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

// DICOM's stored type: BitsAllocated and PixelRepresentation.
int DICOMStoredType(vtkDICOMMetaData* meta)
{
  if (!meta || !meta->Has(DC::BitsAllocated))
  {
    return VTK_VOID;
  }
  const int bits = meta->Get(DC::BitsAllocated).AsInt();
  const bool isSigned = meta->Get(DC::PixelRepresentation).AsInt() == 1;
  switch (bits)
  {
    case 8:
      return isSigned ? VTK_SIGNED_CHAR : VTK_UNSIGNED_CHAR;
    case 16:
      return isSigned ? VTK_SHORT : VTK_UNSIGNED_SHORT;
    case 32:
      return isSigned ? VTK_INT : VTK_UNSIGNED_INT;
    default:
      return VTK_VOID;
  }
}

bool HasDICOMPreamble(const std::string& path)
{
  char head[132] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(head, sizeof(head));
  return in.gcount() == 132 && std::memcmp(head + 128, "DICM", 4) == 0;
}

// The regular files of `folder` (links followed), sorted by name, whatever readdir's order.
std::vector<std::string> RegularFilesIn(const std::string& folder)
{
  std::vector<std::string> files;
  if (DIR* dir = opendir(folder.c_str()))
  {
    while (dirent* entry = readdir(dir))
    {
      const std::string path = folder + "/" + entry->d_name;
      struct stat info;
      if (stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode))
      {
        files.push_back(path);
      }
    }
    closedir(dir);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The files of `folder` that look like DICOM (the "DICM" preamble, or a .dcm name) but that
// vtkDICOMDirectory did not take into `series`: a broken or cut slice would otherwise leave a
// gap in the volume without a word.
std::string UnreadDICOMFile(const std::string& folder, vtkStringArray* series, int& count)
{
  std::set<std::string> taken;
  for (vtkIdType i = 0; series && i < series->GetNumberOfValues(); ++i)
  {
    taken.insert(vtkShadeKitPathPolicy::Canonical(series->GetValue(i)));
  }
  std::string first;
  count = 0;
  for (const std::string& path : RegularFilesIn(folder))
  {
    if (path[path.find_last_of('/') + 1] != '.' &&
        (HasDICOMPreamble(path) || Header::FromExtension(path) == Header::DICOM) &&
        taken.count(vtkShadeKitPathPolicy::Canonical(path)) == 0)
    {
      first = first.empty() ? path : first; // the files come sorted
      ++count;
    }
  }
  return first;
}

// Every file of `folder` that vtk-dicom would parse as DICOM (or that says it is one), its
// element lengths checked against its size first (vtkShadeKitVolumeHeader::CheckDICOMLengths):
// vtkDICOMDirectory parses each one's header. `checked` collects them; the problem names the file.
bool CheckDICOMFolder(const std::string& folder, std::set<std::string>& checked, bool& compressed, std::string& problem)
{
  for (const std::string& path : RegularFilesIn(folder)) // sorted: the first bad file by name
  {
    if (!HasDICOMPreamble(path) && !vtkDICOMUtilities::IsDICOMFile(path.c_str()))
    {
      continue;
    }
    std::string syntax;
    if (!Header::CheckDICOMLengths(path, problem, &syntax))
    {
      problem = path.substr(path.find_last_of('/') + 1) + " (one of the folder's files): " + problem;
      return false;
    }
    checked.insert(vtkShadeKitPathPolicy::Canonical(path));
    compressed = compressed || Header::IsCompressedSyntax(syntax);
  }
  return true;
}

// Debian's GDCM, which vtk-dicom hands compressed pixel data to, is built with its assertions:
// a corrupt compressed file can abort the process inside it (the DICOM fuzz target found one in
// a JPEG 2000 file). So compressed files are decoded first in a child process, whose abort is
// then a clean error; the child's image is thrown away. (This doubles the decoding time of
// compressed series, and only theirs.)
bool DecodesInAChild(vtkStringArray* files, const std::string& file, std::string& problem)
{
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0)
  {
    return true; // no process to spare: read as before
  }
  if (child == 0)
  {
    // An abort kills it (whatever handler the parent had, a fuzzer's or a crash reporter's).
    for (int sig : { SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL })
    {
      std::signal(sig, SIG_DFL);
    }
    // Silent: what it would say, the parent's own reading says again. Nor does it write to any
    // other file of the parent's (a socket, a log, a sanitizer's copy of stderr): those it closes.
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0)
    {
      dup2(null, 1);
      dup2(null, 2);
    }
    close_range(3, ~0u, 0);
    vtkObject::GlobalWarningDisplayOff();
    try
    {
      vtkNew<vtkDICOMReader> reader;
      if (files)
        reader->SetFileNames(files);
      else
        reader->SetFileName(file.c_str());
      reader->Update();
    }
    catch (...)
    {
      // Never unwind into the parent's frames: this copy would go on as the reader's caller.
      // A decoder that throws is no abort: the parent's own reading reports what it threw.
    }
    _exit(0); // no destructors, no leak check: only whether it got here counts
  }
  int status = 0;
  // A decoder that hangs is stopped after two minutes.
  for (int waited = 0; waitpid(child, &status, WNOHANG) == 0; ++waited)
  {
    if (waited == 120 * 100)
    {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      problem = "the DICOM decoder (GDCM) did not finish decoding its compressed pixel data in 2 minutes";
      return false;
    }
    usleep(10000);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    problem = "its compressed pixel data made the DICOM decoder (GDCM) abort (" +
      (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                           : "exit status " + std::to_string(WEXITSTATUS(status))) +
      "): it is corrupt";
    return false;
  }
  return true;
}

// vtk-dicom stacks frames as slices when it can place them (ImagePositionPatient per frame);
// frames it cannot place come out as extra components, which would not be a volume.
bool CheckDICOMComponents(vtkImageData* image, vtkDICOMMetaData* meta, std::string& problem)
{
  const int samples = meta && meta->Has(DC::SamplesPerPixel) ? meta->Get(DC::SamplesPerPixel).AsInt() : 1;
  if (image->GetNumberOfScalarComponents() != std::max(1, samples))
  {
    problem = "vtk-dicom could not place its frames as slices (it returned " +
      std::to_string(image->GetNumberOfScalarComponents()) + " values a voxel for " + std::to_string(samples) +
      " samples a pixel; the frames have no positions it reads)";
    return false;
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitVolumeFileReader::vtkShadeKitVolumeFileReader() = default;

vtkShadeKitVolumeFileReader::~vtkShadeKitVolumeFileReader() = default;

void vtkShadeKitVolumeFileReader::Forget()
{
  this->Format.clear();
  this->FileScalarType = VTK_VOID;
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeFileReader::IsVolumeFileName(const std::string& fileName)
{
  return Header::FromExtension(fileName) != Header::Unknown;
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeFileReader::CheckReadable(const std::string& fileName, std::string& problem)
{
  if (IsFolder(fileName))
  {
    return true; // a DICOM series: vtkDICOMDirectory judges its files
  }
  if (!vtkShadeKitInputFile::Check(fileName, "volume file", vtkShadeKitInputFile::MeshLimit, problem))
  {
    return false;
  }
  std::string head;
  bool gzip = false;
  if (!Header::ReadHead(fileName, 512, head, gzip, problem))
  {
    problem = fileName + ": " + problem;
    return false;
  }
  if (Header::Detect(reinterpret_cast<const unsigned char*>(head.data()), head.size()) == Header::Unknown &&
      !IsVolumeFileName(fileName))
  {
    problem = fileName +
      ": not a volume format ShadeKit reads (NIfTI-1 .nii/.nii.gz, MetaImage .mha/.mhd, INR .inr/.inr.gz, "
      ".vti, DICOM files or a folder of them)";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeFileReader::Validate(vtkImageData* image, std::string& problem)
{
  if (!image)
  {
    problem = "there is no image";
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    problem = "it holds no voxels";
    return false;
  }
  if (!Header::CheckSpacing(image->GetSpacing(), problem))
  {
    return false;
  }
  const double* origin = image->GetOrigin();
  const double* direction = image->GetDirectionMatrix()->GetData();
  for (int k = 0; k < 9; ++k)
  {
    if (!std::isfinite(direction[k]) || (k < 3 && !std::isfinite(origin[k])))
    {
      problem = "its origin or direction matrix is not finite";
      return false;
    }
  }
  if (std::fabs(vtkMatrix3x3::Determinant(direction)) < 1e-6)
  {
    problem = "its direction matrix is singular";
    return false;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const vtkIdType voxels = vtkIdType(dims[0]) * dims[1] * dims[2];
  if (!scalars || scalars->GetNumberOfTuples() != voxels)
  {
    problem = "it holds " + std::to_string(scalars ? scalars->GetNumberOfTuples() : 0) + " voxels for a size of " +
      std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]);
    return false;
  }
  if (scalars->GetDataType() == VTK_FLOAT || scalars->GetDataType() == VTK_DOUBLE)
  {
    const vtkIdType values = scalars->GetNumberOfValues();
    vtkIdType bad = 0, first = -1;
    const auto count = [&](const auto* data)
    {
      for (vtkIdType v = 0; v < values; ++v)
      {
        if (!std::isfinite(data[v]))
        {
          first = first < 0 ? v : first;
          ++bad;
        }
      }
    };
    if (scalars->GetDataType() == VTK_FLOAT)
      count(static_cast<const float*>(scalars->GetVoidPointer(0)));
    else
      count(static_cast<const double*>(scalars->GetVoidPointer(0)));
    if (bad > 0)
    {
      const vtkIdType voxel = first / scalars->GetNumberOfComponents();
      problem = std::to_string(bad) + " of its " + std::to_string(values) +
        " voxel values are NaN or infinite (the first at voxel " + std::to_string(voxel % dims[0]) + ", " +
        std::to_string((voxel / dims[0]) % dims[1]) + ", " + std::to_string(voxel / (vtkIdType(dims[0]) * dims[1])) +
        ")";
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeFileReader::ReadWhole(vtkSmartPointer<vtkImageData>& result, std::string& problem)
{
  const std::string& path = this->GetFileName();
  if (path.empty())
  {
    problem = "no file name was given";
    return false;
  }
  std::string readable;
  if (!CheckReadable(path, readable))
  {
    // CheckReadable's messages start with the file's name already.
    problem = readable.rfind(path + ": ", 0) == 0 ? readable.substr(path.size() + 2) : readable;
    return false;
  }
  vtkSmartPointer<vtkImageData> image;

  if (IsFolder(path))
  {
    std::set<std::string> checked;
    bool compressed = false;
    if (!CheckDICOMFolder(path, checked, compressed, problem))
      return false;
    vtkNew<vtkDICOMDirectory> folder;
    folder->SetDirectoryName(path.c_str());
    folder->SetScanDepth(1);
    {
      vtkShadeKitStderrCapture quiet;
      folder->Update();
    }
    if (folder->GetNumberOfSeries() == 0)
    {
      problem = "the folder holds no DICOM image series";
      return false;
    }
    if (folder->GetNumberOfSeries() > 1)
    {
      problem = "the folder holds " + std::to_string(folder->GetNumberOfSeries()) +
        " DICOM series; give a folder with one series, or one file";
      return false;
    }
    int unread = 0;
    const std::string broken = UnreadDICOMFile(path, folder->GetFileNamesForSeries(0), unread);
    if (unread > 0)
    {
      problem = std::to_string(unread) + " of the folder's DICOM files cannot be read as part of its series (" +
        broken.substr(broken.find_last_of('/') + 1) + ": corrupt, cut short or of another kind)";
      return false;
    }
    // A DICOMDIR may name files outside the folder: those are checked before they are read.
    vtkStringArray* series = folder->GetFileNamesForSeries(0);
    for (vtkIdType i = 0; i < series->GetNumberOfValues(); ++i)
    {
      const std::string file = series->GetValue(i);
      if (checked.count(vtkShadeKitPathPolicy::Canonical(file)) == 0 && !Header::CheckDICOMLengths(file, problem))
      {
        problem = file + " (named by the folder's DICOMDIR): " + problem;
        return false;
      }
    }
    if (compressed && !DecodesInAChild(series, "", problem))
      return false;
    vtkNew<vtkDICOMReader> reader;
    reader->SetFileNames(series);
    reader->SetMemoryRowOrderToFileNative();
    if (!RunReader(reader, this->MemoryLimit, image, problem))
      return false;
    this->Format = Header::FormatName(Header::DICOM);
    this->FileScalarType = DICOMStoredType(reader->GetMetaData());
    vtkNew<vtkMatrix4x4> identity;
    if (!CheckDICOMComponents(image, reader->GetMetaData(), problem) ||
        !ApplyPatientMatrix(image, reader->GetPatientMatrix() ? reader->GetPatientMatrix() : identity.Get(), false,
                            problem))
      return false;
  }
  else
  {
    std::string head;
    bool gzip = false;
    if (!Header::ReadHead(path, 512, head, gzip, problem))
      return false;
    const auto* bytes = reinterpret_cast<const unsigned char*>(head.data());
    Header::Format format = Header::Detect(bytes, head.size());
    if (format == Header::Unknown)
    {
      format = Header::FromExtension(path);
    }
    if (gzip && format != Header::NIfTI && format != Header::INR)
    {
      problem =
        std::string("a gzip-compressed ") + Header::FormatName(format) + " file is not read (only .nii.gz and .inr.gz)";
      return false;
    }
    Header::Sizes sizes;
    switch (format)
    {
      case Header::NIfTI:
      {
        if (!Header::ParseNIfTI(bytes, head.size(), sizes, problem) ||
            !CheckDeclaredSizes(path, sizes, gzip, this->MemoryLimit, problem))
          return false;
        vtkNew<vtkNIFTIImageReader> reader;
        reader->SetFileName(path.c_str());
        if (!RunReader(reader, this->MemoryLimit, image, problem))
          return false;
        this->FileScalarType = image->GetScalarType();
        if (!ApplyNIfTIRescale(image, reader->GetRescaleSlope(), reader->GetRescaleIntercept(), problem))
          return false;
        // sform when its code is above 0, else qform, else none: VTK's matrices already hold its
        // slice reversal (QFac), relative to its own data coordinates.
        vtkNIFTIImageHeader* nifti = reader->GetNIFTIHeader();
        vtkMatrix4x4* matrix = nullptr;
        if (nifti && nifti->GetSFormCode() > 0 && reader->GetSFormMatrix())
          matrix = reader->GetSFormMatrix();
        else if (nifti && nifti->GetQFormCode() > 0 && reader->GetQFormMatrix())
          matrix = reader->GetQFormMatrix();
        if (matrix)
        {
          if (!ApplyPatientMatrix(image, matrix, true, problem))
            return false;
        }
        else
        {
          const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
          image->SetDirectionMatrix(identity);
        }
        break;
      }
      case Header::INR:
      {
        if (!Header::ParseINR(head.data(), head.size(), sizes, problem))
        {
          // the header may be longer than what was looked at
          std::string longer;
          if (!Header::ReadHead(path, 64 << 10, longer, gzip, problem) ||
              !Header::ParseINR(longer.data(), longer.size(), sizes, problem))
            return false;
        }
        if (!CheckDeclaredSizes(path, sizes, gzip, this->MemoryLimit, problem))
          return false;
        vtkNew<vtkShadeKitINRReader> reader;
        reader->SetFileName(path.c_str());
        if (!RunReader(reader, this->MemoryLimit, image, problem))
        {
          if (!reader->GetErrorMessage().empty())
            problem = reader->GetErrorMessage().substr(std::min(reader->GetErrorMessage().size(), path.size() + 2));
          return false;
        }
        this->FileScalarType = image->GetScalarType();
        const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
        image->SetDirectionMatrix(identity);
        break;
      }
      case Header::MetaImage:
      {
        std::string text;
        if (!Header::ReadHead(path, 64 << 10, text, gzip, problem) ||
            !Header::ParseMetaImage(text.data(), text.size(), sizes, problem))
          return false;
        std::string dataPath = path;
        if (!sizes.DataFile.empty())
        {
          dataPath = FolderOf(path) + "/" + sizes.DataFile;
          std::string dataProblem;
          if (!vtkShadeKitInputFile::Check(dataPath, "MetaImage data file", vtkShadeKitInputFile::MeshLimit,
                                           dataProblem))
          {
            problem = "its data file: " + dataProblem;
            return false;
          }
        }
        if (!CheckDeclaredSizes(dataPath, sizes, false, this->MemoryLimit, problem))
          return false;
        vtkNew<vtkMetaImageReader> reader;
        reader->SetFileName(path.c_str());
        if (!RunReader(reader, this->MemoryLimit, image, problem))
          return false;
        this->FileScalarType = image->GetScalarType();
        // VTK 9.1's reader keeps Offset as the origin and drops TransformMatrix: the header's.
        image->SetDirectionMatrix(sizes.Direction);
        break;
      }
      case Header::VTI:
      {
        vtkNew<vtkXMLImageDataReader> reader;
        reader->SetFileName(path.c_str());
        if (!RunReader(reader, this->MemoryLimit, image, problem))
          return false;
        this->FileScalarType = image->GetScalarType();
        break;
      }
      case Header::DICOM:
      {
        std::string syntax;
        if (!Header::CheckDICOMLengths(path, problem, &syntax) ||
            (Header::IsCompressedSyntax(syntax) && !DecodesInAChild(nullptr, path, problem)))
          return false;
        vtkNew<vtkDICOMReader> reader;
        reader->SetFileName(path.c_str());
        reader->SetMemoryRowOrderToFileNative();
        if (!RunReader(reader, this->MemoryLimit, image, problem))
          return false;
        this->FileScalarType = DICOMStoredType(reader->GetMetaData());
        vtkNew<vtkMatrix4x4> identity;
        if (!CheckDICOMComponents(image, reader->GetMetaData(), problem) ||
            !ApplyPatientMatrix(image, reader->GetPatientMatrix() ? reader->GetPatientMatrix() : identity.Get(), false,
                                problem))
          return false;
        break;
      }
      default:
        problem = "not a volume format ShadeKit reads";
        return false;
    }
    this->Format = Header::FormatName(format);
    if (sizes.Dimensions[0] > 1 || sizes.Dimensions[1] > 1 || sizes.Dimensions[2] > 1)
    {
      // What the reader returned must be what the header declared.
      int dims[3];
      image->GetDimensions(dims);
      for (int k = 0; k < 3; ++k)
      {
        if (static_cast<std::uint64_t>(dims[k]) != sizes.Dimensions[k])
        {
          problem = "its header declares " + std::to_string(sizes.Dimensions[0]) + " x " +
            std::to_string(sizes.Dimensions[1]) + " x " + std::to_string(sizes.Dimensions[2]) +
            " voxels, but the reader returned " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
            std::to_string(dims[2]);
          return false;
        }
      }
    }
  }

  if (!Validate(image, problem))
    return false;
  if (this->FileScalarType == VTK_VOID)
    this->FileScalarType = image->GetScalarType();
  const auto tag = [&](const char* name, const std::string& value)
  {
    vtkNew<vtkStringArray> array;
    array->SetName(name);
    array->InsertNextValue(value);
    image->GetFieldData()->AddArray(array);
  };
  vtkNew<vtkFieldData> fields; // not the reader's: ShallowCopy shared it
  image->SetFieldData(fields);
  tag("ShadeKitVolumeFormat", this->Format);
  tag("ShadeKitFileScalarType", vtkImageScalarTypeNameMacro(this->FileScalarType));
  result = image;
  return true;
}

//------------------------------------------------------------------------------
void vtkShadeKitVolumeFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MemoryLimit: " << this->MemoryLimit << "\n";
  os << indent << "Format: " << this->Format << "\n";
}
