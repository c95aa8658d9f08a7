// SPDX-License-Identifier: BSD-3-Clause
#include "ReaderHazards.h"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <set>
#include <sstream>

namespace globalcube
{
namespace cli
{
namespace
{
/// The first word of a binary array's header at @p position of @p bytes (base64 or raw), or 0.
std::uint64_t ReadFirstHeaderWord(
  const std::string& bytes, std::size_t position, bool base64, std::size_t wordSize, bool bigEndian)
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

/// An ascii DataArray of the PointData or CellData of @p piece (of @p extent) with fewer values
/// than its tuples need, described; empty if there is none.
std::string FindShortAsciiArray(
  vtkXMLDataElement* piece, const int extent[6], const std::string& bytes)
{
  long long points = 1;
  long long cells = 1;
  for (int axis = 0; axis < 3; ++axis)
  {
    const long long size = static_cast<long long>(extent[2 * axis + 1]) - extent[2 * axis] + 1;
    points *= std::max(0LL, size);
    cells *= std::max(1LL, size - 1);
  }
  for (const char* association : { "PointData", "CellData" })
  {
    vtkXMLDataElement* data = piece->FindNestedElementWithName(association);
    for (int j = 0; data && j < data->GetNumberOfNestedElements(); ++j)
    {
      vtkXMLDataElement* array = data->GetNestedElement(j);
      const char* format = array->GetAttribute("format");
      if (!format || std::string(format) != "ascii" || array->GetAttribute("offset"))
      {
        continue;
      }
      int components = 1;
      array->GetScalarAttribute("NumberOfComponents", components);
      // The parser does not keep inline data: it lies between the start tag and the next tag.
      const std::size_t tag = static_cast<std::size_t>(array->GetXMLByteIndex());
      const std::size_t begin = tag < bytes.size() ? bytes.find('>', tag) : std::string::npos;
      const std::size_t end = begin == std::string::npos ? begin : bytes.find('<', begin);
      std::istringstream values(
        end == std::string::npos ? std::string() : bytes.substr(begin + 1, end - begin - 1));
      long long count = 0;
      for (std::string value; values >> value;)
      {
        ++count;
      }
      const long long needed =
        std::max(1, components) * (std::string(association) == "CellData" ? cells : points);
      if (count < needed)
      {
        const char* name = array->GetAttribute("Name");
        std::ostringstream text;
        text << "the ascii array '" << (name ? name : "") << "' of a Piece's " << association
             << " holds " << count << " values where its tuples need " << needed;
        return text.str();
      }
    }
  }
  return std::string();
}
} // namespace

/// The attributes are read as the reader reads them (an extent is the first 6 integers).
std::string FindReaderHazard(const std::string& bytes)
{
  std::istringstream stream(bytes);
  vtkNew<vtkXMLDataParser> parser;
  parser->SetStream(&stream);
  vtkXMLDataElement* root = parser->Parse() ? parser->GetRootElement() : nullptr;
  if (!root)
  {
    return std::string(); // the reader will not get as far as the arrays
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
      return "a compressed array's header announces more blocks than the whole file holds";
    }
  }
  vtkXMLDataElement* image = root->FindNestedElementWithName("ImageData");
  if (!image)
  {
    return std::string();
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
          std::ostringstream text;
          text << "a Piece's Extent (" << extent[0] << " " << extent[1] << " " << extent[2] << " "
               << extent[3] << " " << extent[4] << " " << extent[5]
               << ") is not inside the WholeExtent (" << whole[0] << " " << whole[1] << " "
               << whole[2] << " " << whole[3] << " " << whole[4] << " " << whole[5] << ")";
          return text.str();
        }
      }
    }
    // An ascii array shorter than its tuples: the reader reads past its end (SIGSEGV in
    // vtkXMLDataReader::ReadPieceData).
    if (hasWholeExtent && piece->GetVectorAttribute("Extent", 6, extent) == 6)
    {
      const std::string shortArray = FindShortAsciiArray(piece, extent, bytes);
      if (!shortArray.empty())
      {
        return shortArray;
      }
    }
    vtkXMLDataElement* cells = piece->FindNestedElementWithName("CellData");
    std::set<std::string> names;
    for (int j = 0; cells && j < cells->GetNumberOfNestedElements(); ++j)
    {
      const char* name = cells->GetNestedElement(j)->GetAttribute("Name");
      if (name && !names.insert(name).second)
      {
        return std::string("a Piece's CellData holds two arrays named '") + name + "'";
      }
    }
  }
  return std::string();
}

} // namespace cli
} // namespace globalcube
