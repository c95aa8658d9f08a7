#!/usr/bin/env python3
"""Compare the arrays of two .vti results of `globalcube solve`, voxel by voxel.

    compare-vti.py A.vti B.vti [--arrays IncidentRadiation,Radiosity] [--tolerance 1e-4]
                   [--floor 1e-3] [--label TEXT] [--csv FILE]

For each named array (point or cell data, every component) it prints the largest relative
difference |b - a| / |a| over the values whose magnitude is above FLOOR times the array's largest
magnitude in A, and exits with status 1 when any array differs by more than TOLERANCE, when an
array is missing, or when the grids differ. With --csv it appends one row per array
(label,array,values,compared,max_relative_difference,tolerance,agree).

Python's standard library only (any Python 3.6 or later): the kit runs where no VTK Python
module matches the interpreter. It reads what VTK's XML writer writes: inline ascii or binary
(base64) arrays and the appended section, raw or base64, uncompressed or zlib-compressed,
UInt32 or UInt64 headers, either byte order.
"""
import argparse
import base64
import struct
import sys
import xml.etree.ElementTree as ElementTree
import zlib

TYPES = {
    "Int8": "b", "UInt8": "B", "Int16": "h", "UInt16": "H", "Int32": "i", "UInt32": "I",
    "Int64": "q", "UInt64": "Q", "Float32": "f", "Float64": "d",
}


class VtiError(Exception):
    pass


def fail(message):
    print("compare-vti: error: " + message, file=sys.stderr)
    sys.exit(1)


class VtiFile:
    """The image extent and the named data arrays of one .vti file."""

    def __init__(self, path):
        self.path = path
        try:
            with open(path, "rb") as stream:
                data = stream.read()
        except OSError as error:
            raise VtiError("cannot read '%s': %s" % (path, error.strerror))
        # The appended section is binary: parse only the XML before it.
        marker = data.find(b"<AppendedData")
        self.appended = b""
        self.appended_encoding = "raw"
        if marker >= 0:
            start = data.index(b">", marker) + 1
            underscore = data.index(b"_", start)
            end = data.rfind(b"</AppendedData>")
            if end < 0:
                raise VtiError("'%s' is truncated (no </AppendedData>)" % path)
            opening = data[marker:start].decode("ascii", "replace")
            self.appended_encoding = "base64" if 'encoding="base64"' in opening else "raw"
            # Offsets count from the byte after the underscore.
            self.appended = data[underscore + 1:end]
            xml_text = data[:marker] + b"</VTKFile>"
        else:
            xml_text = data
        try:
            root = ElementTree.fromstring(xml_text)
        except ElementTree.ParseError as error:
            raise VtiError("'%s' is not VTK XML: %s" % (path, error))
        if root.tag != "VTKFile" or root.get("type") != "ImageData":
            raise VtiError("'%s' is not a VTK ImageData file" % path)
        self.big_endian = root.get("byte_order", "LittleEndian") == "BigEndian"
        self.header = "Q" if root.get("header_type", "UInt32") == "UInt64" else "I"
        self.compressed = root.get("compressor", "") != ""
        if self.compressed and root.get("compressor") != "vtkZLibDataCompressor":
            raise VtiError("'%s' uses %s, only zlib is read" % (path, root.get("compressor")))
        image = root.find("ImageData")
        if image is None:
            raise VtiError("'%s' has no ImageData element" % path)
        self.extent = image.get("WholeExtent")
        self.arrays = {}
        for piece in image.findall("Piece"):
            for section in ("PointData", "CellData"):
                element = piece.find(section)
                if element is None:
                    continue
                for array in element.findall("DataArray"):
                    name = array.get("Name")
                    if name and name not in self.arrays:
                        self.arrays[name] = array

    def _order(self):
        return ">" if self.big_endian else "<"

    def _decode_block(self, raw):
        """The bytes of one binary array whose header starts @p raw (bytes, not base64)."""
        order = self._order()
        size = struct.calcsize(self.header)
        if not self.compressed:
            (count,) = struct.unpack_from(order + self.header, raw, 0)
            return raw[size:size + count]
        blocks, _, _ = struct.unpack_from(order + self.header * 3, raw, 0)
        sizes = struct.unpack_from(order + self.header * blocks, raw, 3 * size)
        position = (3 + blocks) * size
        out = []
        for compressed_size in sizes:
            out.append(zlib.decompress(raw[position:position + compressed_size]))
            position += compressed_size
        return b"".join(out)

    def _appended_bytes(self, offset):
        order = self._order()
        size = struct.calcsize(self.header)
        if self.appended_encoding == "raw":
            data = self.appended
            if not self.compressed:
                (count,) = struct.unpack_from(order + self.header, data, offset)
                return data[offset + size:offset + size + count]
            (blocks,) = struct.unpack_from(order + self.header, data, offset)
            sizes = struct.unpack_from(order + self.header * blocks, data, offset + 3 * size)
            length = (3 + blocks) * size + sum(sizes)
            return self._decode_block(data[offset:offset + length])
        # base64 appended data: the header and the data are encoded separately when compressed.
        text = self.appended[offset:].strip()
        if not self.compressed:
            head = base64.b64decode(text[:((size + 2) // 3) * 4])
            (count,) = struct.unpack_from(order + self.header, head, 0)
            whole = base64.b64decode(text[:(((size + count) + 2) // 3) * 4])
            return whole[size:size + count]
        first = base64.b64decode(text[:((3 * size + 2) // 3) * 4])
        (blocks,) = struct.unpack_from(order + self.header, first, 0)
        header_chars = (((3 + blocks) * size + 2) // 3) * 4
        header = base64.b64decode(text[:header_chars])
        sizes = struct.unpack_from(order + self.header * blocks, header, 3 * size)
        payload = base64.b64decode(text[header_chars:header_chars + ((sum(sizes) + 2) // 3) * 4])
        return self._decode_block(header + payload)

    def values(self, name):
        array = self.arrays.get(name)
        if array is None:
            raise VtiError("'%s' has no array %s (it has: %s)"
                           % (self.path, name, ", ".join(sorted(self.arrays)) or "none"))
        kind = TYPES.get(array.get("type", ""))
        if kind is None:
            raise VtiError("'%s': array %s has type %s" % (self.path, name, array.get("type")))
        form = array.get("format", "ascii")
        if form == "ascii":
            return [float(value) for value in (array.text or "").split()]
        if form == "appended":
            raw = self._appended_bytes(int(array.get("offset", "0")))
        elif form == "binary":
            raw = self._decode_block(base64.b64decode((array.text or "").strip()))
        else:
            raise VtiError("'%s': array %s has format %s" % (self.path, name, form))
        count = len(raw) // struct.calcsize(kind)
        return list(struct.unpack(self._order() + kind * count, raw[:count * struct.calcsize(kind)]))


def compare(a, b, floor):
    """(compared values, the largest relative difference) of b against a."""
    largest = max((abs(x) for x in a), default=0.0)
    threshold = floor * largest
    worst = 0.0
    compared = 0
    for x, y in zip(a, b):
        if y != y or abs(y) == float("inf"):
            return compared, float("inf")
        if abs(x) > threshold and x != 0.0:
            compared += 1
            worst = max(worst, abs(y - x) / abs(x))
    return compared, worst


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("a", help="the reference result (e.g. the CPU backend's)")
    parser.add_argument("b", help="the result compared with it (e.g. the OpenGL backend's)")
    parser.add_argument("--arrays", default="IncidentRadiation,Radiosity")
    parser.add_argument("--tolerance", type=float, default=1e-4)
    parser.add_argument("--floor", type=float, default=1e-3)
    parser.add_argument("--label", default="")
    parser.add_argument("--csv", default="")
    options = parser.parse_args()
    try:
        a = VtiFile(options.a)
        b = VtiFile(options.b)
        if a.extent != b.extent:
            fail("the grids differ: %s has extent %s, %s has %s"
                 % (options.a, a.extent, options.b, b.extent))
        rows = []
        agree = True
        for name in [n for n in options.arrays.split(",") if n]:
            values_a = a.values(name)
            values_b = b.values(name)
            if len(values_a) != len(values_b) or not values_a:
                fail("array %s has %d values in %s and %d in %s"
                     % (name, len(values_a), options.a, len(values_b), options.b))
            compared, worst = compare(values_a, values_b, options.floor)
            ok = compared > 0 and worst <= options.tolerance
            agree = agree and ok
            rows.append((options.label, name, len(values_a), compared, worst, options.tolerance,
                         "yes" if ok else "no"))
            prefix = options.label + " " if options.label else ""
            if compared == 0:
                print("%s%s: nothing to compare, every value of %s is 0: DISAGREE"
                      % (prefix, name, options.a))
                continue
            print("%s%s: %d of %d values above %g of the largest, max relative difference %.3e "
                  "(tolerance %g): %s" % (prefix, name, compared, len(values_a), options.floor,
                                          worst, options.tolerance,
                                          "agree" if ok else "DISAGREE"))
    except VtiError as error:
        fail(str(error))
    if options.csv:
        with open(options.csv, "a") as stream:
            for row in rows:
                stream.write("%s,%s,%d,%d,%.6e,%g,%s\n" % row)
    sys.exit(0 if agree else 1)


if __name__ == "__main__":
    main()
