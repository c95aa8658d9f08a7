// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FuzzImageInput.cxx
 * libFuzzer target over the command line's input path: every input is the content of a .vti file,
 * read by globalcube::cli::ReadImage (Apps/CommandLine.cxx, compiled in) exactly as
 * `globalcube solve` reads its input file, and an image that reads is solved by
 * vtkGlobalCubeRadiosity on the CPU backend, flat and with one hierarchy level. Whatever the bytes,
 * the run must end in a UsageError, in filter errors with no output, or in finite results: a
 * crash, a hang, an uncaught exception or a NaN/Inf in the outputs (abort() here) is a bug, and
 * libFuzzer keeps the input that did it. Inputs that hit the known bugs below (IsKnownReaderBug,
 * HasKnownNonFiniteResult) are skipped, so that every run looks for new ones.
 *
 * The file goes through a real temporary file (not vtkXMLReader's input string) because
 * ReadImage's own checks (cannot open, not a .vti file) work on the path.
 */
#include "CommandLine.h"
#include "vtkGlobalCubeRadiosity.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

namespace
{
// Larger images only make inputs slower, not different: each input must run in milliseconds.
constexpr vtkIdType MaximumPoints = 4096;

std::string InputPath;

void RemoveInputFile()
{
  if (!InputPath.empty())
  {
    std::remove(InputPath.c_str());
  }
}

/// The first word of a binary array's header at @p position of @p bytes (base64 or raw), or 0.
std::uint64_t ReadFirstHeaderWord(const std::string& bytes, std::size_t position, bool base64,
  std::size_t wordSize, bool bigEndian)
{
  unsigned char word[9] = {};
  if (base64)
  {
    // The header is encoded on its own: its first word is in the first ceil(size / 3) quads.
    std::size_t decoded = 0;
    for (std::size_t quad = 0; quad < (wordSize + 2) / 3; ++quad)
    {
      unsigned int bits = 0;
      for (int i = 0; i < 4; ++i)
      {
        static const std::string alphabet =
          "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const std::size_t at = position + 4 * quad + i;
        const std::size_t value = at < bytes.size() ? alphabet.find(bytes[at]) : std::string::npos;
        bits = (bits << 6) | (value == std::string::npos ? 0u : static_cast<unsigned int>(value));
      }
      for (int i = 2; i >= 0 && decoded < sizeof(word); --i)
      {
        word[decoded++] = static_cast<unsigned char>(bits >> (8 * i));
      }
    }
  }
  else if (position + wordSize <= bytes.size())
  {
    std::copy_n(bytes.data() + position, wordSize, word);
  }
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < wordSize; ++i)
  {
    value |= static_cast<std::uint64_t>(word[bigEndian ? wordSize - 1 - i : i]) << (8 * i);
  }
  return value;
}

/// Whether @p element (or one nested in it) is a compressed array whose header announces more
/// block sizes than the whole file could hold.
bool HasImpossibleBlockCount(vtkXMLDataElement* element, const std::string& bytes,
  vtkXMLDataParser* parser, vtkXMLDataElement* appended, std::size_t wordSize, bool bigEndian)
{
  const std::string name = element->GetName() ? element->GetName() : "";
  const char* format = element->GetAttribute("format");
  if (name == "DataArray" || name == "Array")
  {
    std::uint64_t blocks = 0;
    vtkTypeInt64 offset = 0;
    // As vtkXMLDataReader: an array with an offset is appended data, whatever its format.
    if (element->GetAttribute("offset"))
    {
      const char* encoding = appended ? appended->GetAttribute("encoding") : nullptr;
      if (appended && element->GetScalarAttribute("offset", offset) && offset >= 0)
      {
        blocks = ReadFirstHeaderWord(bytes,
          static_cast<std::size_t>(parser->GetAppendedDataPosition() + offset),
          !encoding || std::string(encoding) != "raw", wordSize, bigEndian);
      }
    }
    else if (format && std::string(format) == "binary")
    {
      // Inline: base64 after the start tag (and blanks).
      std::size_t position = bytes.find('>', static_cast<std::size_t>(element->GetXMLByteIndex()));
      position = position == std::string::npos ? bytes.size() : position + 1;
      while (position < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[position])))
      {
        ++position;
      }
      blocks = ReadFirstHeaderWord(bytes, position, true, wordSize, bigEndian);
    }
    if (blocks > bytes.size() / wordSize)
    {
      return true;
    }
  }
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
  {
    if (HasImpossibleBlockCount(
          element->GetNestedElement(i), bytes, parser, appended, wordSize, bigEndian))
    {
      return true;
    }
  }
  return false;
}

/**
 * Known VTK bugs, skipped so that the fuzzer looks for others. VTK 9.2's vtkXMLImageDataReader
 * (ParaView 5.11), and so `globalcube solve`,
 *  - crashes (SIGSEGV in vtkXMLStructuredDataReader::ReadSubExtent from ReadArrayForCells) on a
 *    Piece whose Extent is not inside the WholeExtent and that has CellData arrays (with PointData
 *    arrays it reports an error, but leaks the array iterators);
 *  - crashes the same way on a Piece whose CellData holds two arrays of the same Name;
 *  - allocates what the header of a compressed array announces (vtkXMLDataParser::
 *    ReadCompressionHeader: a vector of one word per block) before reading any of it, so that a
 *    file of 1 KiB can make it take and fill up to 16 GiB.
 * ReadImage does not refuse such files before reading them: remove this once it does. The
 * attributes are read as the reader reads them (an extent is the first 6 integers).
 */
bool IsKnownReaderBug(const std::string& bytes)
{
  std::istringstream stream(bytes);
  vtkNew<vtkXMLDataParser> parser;
  parser->SetStream(&stream);
  vtkXMLDataElement* root = parser->Parse() ? parser->GetRootElement() : nullptr;
  if (!root)
  {
    return false; // the reader will not get as far as the arrays
  }
  const char* compressor = root->GetAttribute("compressor");
  if (compressor && *compressor)
  {
    const char* headerType = root->GetAttribute("header_type");
    const char* byteOrder = root->GetAttribute("byte_order");
    if (HasImpossibleBlockCount(root, bytes, parser,
          root->FindNestedElementWithName("AppendedData"),
          headerType && std::string(headerType) == "UInt64" ? 8 : 4,
          byteOrder && std::string(byteOrder) == "BigEndian"))
    {
      return true;
    }
  }
  vtkXMLDataElement* image = root->FindNestedElementWithName("ImageData");
  if (!image)
  {
    return false;
  }
  int whole[6];
  const bool hasWholeExtent = image->GetVectorAttribute("WholeExtent", 6, whole) == 6;
  for (int i = 0; i < image->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* piece = image->GetNestedElement(i);
    if (std::string(piece->GetName()) != "Piece")
    {
      continue;
    }
    int extent[6];
    if (hasWholeExtent && piece->GetVectorAttribute("Extent", 6, extent) == 6)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        if (extent[2 * axis] < whole[2 * axis] || extent[2 * axis + 1] > whole[2 * axis + 1])
        {
          return true;
        }
      }
    }
    vtkXMLDataElement* cells = piece->FindNestedElementWithName("CellData");
    std::set<std::string> names;
    for (int j = 0; cells && j < cells->GetNumberOfNestedElements(); ++j)
    {
      const char* name = cells->GetNestedElement(j)->GetAttribute("Name");
      if (name && !names.insert(name).second)
      {
        return true;
      }
    }
  }
  return false;
}

/// The largest finite |value| of the arrays named @p name (point and cell data) of @p image.
double LargestMagnitude(vtkImageData* image, const char* name)
{
  double largest = 0.0;
  for (vtkDataSetAttributes* attributes :
    { static_cast<vtkDataSetAttributes*>(image->GetPointData()),
      static_cast<vtkDataSetAttributes*>(image->GetCellData()) })
  {
    vtkDataArray* array = attributes->GetArray(name);
    for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        // As the conversion reads it: a float (non-finite ones are refused).
        const float value = std::fabs(static_cast<float>(array->GetComponent(i, c)));
        if (std::isfinite(value))
        {
          largest = std::max(largest, static_cast<double>(value));
        }
      }
    }
  }
  return largest;
}

/**
 * Known bugs of the solver, skipped so that the fuzzer looks for others; both give exit status 0
 * with non-finite results. Remove each once the solver handles or refuses such input.
 *  - An Anisotropy g with 0.95 < |g| < 1 passes Medium::Validate, but PhaseTables interpolates
 *    it towards the level g = +-1 (20 x LevelSpacing), whose Henyey-Greenstein phase is 0/0:
 *    every result is NaN.
 *  - A Source near the float range (about 2e38 and above) passes Medium::Validate, but the
 *    IncidentRadiation (and AbsorbedPower) of its voxel overflows the float output: inf. The
 *    bound here keeps well below where scattering's build-up could overflow too.
 */
bool HasKnownNonFiniteResult(vtkImageData* image)
{
  const double g = LargestMagnitude(image, "Anisotropy");
  return (g > 0.95 && g < 1.0) || LargestMagnitude(image, "Source") > 1e30;
}

/// The result array @p name of @p output (point or cell data), or null.
vtkDataArray* GetResult(vtkImageData* output, const char* name)
{
  vtkDataArray* array = output->GetPointData()->GetArray(name);
  return array ? array : output->GetCellData()->GetArray(name);
}

/// Print what went wrong and abort, for libFuzzer to keep the input.
[[noreturn]] void Fail(const std::string& what, int levels)
{
  std::fprintf(stderr, "FuzzImageInput: HierarchyLevels %d: %s\n", levels, what.c_str());
  std::abort();
}

void Solve(vtkImageData* image, int levels)
{
  vtkNew<vtkGlobalCubeRadiosity> radiosity;
  radiosity->SetBackendToCPU();
  radiosity->SetNumberOfThreads(1); // reproducible, and libFuzzer's timeout sees one thread
  radiosity->SetFrameBufferSize(2);
  radiosity->SetMaximumIterations(4);
  radiosity->SetHierarchyLevels(levels);
  radiosity->SetFinalGathers(1);
  // The estimate of a run that is too large is refused (an error) instead of allocated.
  radiosity->SetMemoryLimit(64.0);
  radiosity->SetInputData(image);
  // Its errors are counted (the command line prints the first); warnings go nowhere.
  int errors = 0;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  radiosity->AddObserver(vtkCommand::ErrorEvent, onError);
  vtkNew<vtkCallbackCommand> onWarning;
  radiosity->AddObserver(vtkCommand::WarningEvent, onWarning);
  radiosity->Update();
  const bool refused = errors > 0;
  if (errors > 1)
  {
    Fail(std::to_string(errors) + " errors for one run", levels);
  }

  // Refused input gives one error and no output; accepted input all four results, finite.
  vtkImageData* output = radiosity->GetOutput();
  for (const char* name : { "Radiosity", "RadiosityFaces", "IncidentRadiation", "AbsorbedPower" })
  {
    vtkDataArray* array = GetResult(output, name);
    if (refused)
    {
      if (array)
      {
        Fail(std::string("an error, and yet an output with ") + name, levels);
      }
      continue;
    }
    if (!array)
    {
      Fail(std::string("no error, and no ") + name + " in the output", levels);
    }
    const int components = array->GetNumberOfComponents();
    for (vtkIdType tuple = 0; tuple < array->GetNumberOfTuples(); ++tuple)
    {
      for (int component = 0; component < components; ++component)
      {
        const double value = array->GetComponent(tuple, component);
        if (!std::isfinite(value))
        {
          Fail(std::string(name) + "[" + std::to_string(tuple) + "][" +
              std::to_string(component) + "] = " + std::to_string(value),
            levels);
        }
      }
    }
  }
}
} // namespace

/**
 * LeakSanitizer: VTK 9.2's vtkXMLStructuredDataReader::ReadSubExtent leaks its array iterators
 * (and through them the arrays) whenever it fails to read a piece ("Error reading extent ... from
 * piece 0"); ReadImage reports the error and the command exits, so that is not a bug here.
 */
extern "C" const char* __lsan_default_suppressions()
{
  return "leak:vtkXMLStructuredDataReader::ReadSubExtent\n";
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // As the command line: errors are collected from the algorithms, nothing goes to the terminal.
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  const char* directory = std::getenv("TMPDIR");
  InputPath = std::string(directory && *directory ? directory : "/tmp") + "/globalcube-fuzz-" +
    std::to_string(static_cast<long long>(getpid())) + ".vti";
  std::atexit(RemoveInputFile);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  if (IsKnownReaderBug(bytes))
  {
    return 0;
  }
  {
    std::ofstream file(InputPath, std::ios::binary | std::ios::trunc);
    file << bytes;
    if (!file)
    {
      std::fprintf(stderr, "FuzzImageInput: cannot write '%s'\n", InputPath.c_str());
      std::abort();
    }
  }
  vtkSmartPointer<vtkImageData> image;
  try
  {
    image = globalcube::cli::ReadImage(InputPath);
  }
  catch (const globalcube::cli::UsageError&)
  {
    return 0; // the command line prints it as one line and exits 1
  }
  if (image->GetNumberOfPoints() > MaximumPoints || HasKnownNonFiniteResult(image))
  {
    return 0;
  }
  Solve(image, 0);
  Solve(image, 1);
  return 0;
}
