// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The PLY reader of the command-line tool (tools/ply_reader.h), on files written here byte by
// byte: what it reads (points bit for bit, polygons, skipped elements and properties, every
// format and type CGAL reads and integer coordinates, which CGAL 5.5.1 does not), and what it
// refuses with an input error (the three CGAL 5.5.1 failures of fuzz/regressions, truncation,
// trailing content, bad indices).

#include "ply_reader.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace ply = dm_tool::internal::ply;
using dm_tool::Double_point;
typedef std::vector<std::vector<std::size_t> > Polygons;

std::string temporary_file(const std::string& name, const std::string& content)
{
  const std::string path = "/tmp/dm_test_ply_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

struct Read
{
  std::vector<Double_point> points;
  Polygons polygons;
};

Read read(const std::string& name, const std::string& content)
{
  const std::string path = temporary_file(name, content);
  Read r;
  try {
    ply::read(path, r.points, r.polygons);
  } catch(...) {
    std::remove(path.c_str());
    throw;
  }
  std::remove(path.c_str());
  return r;
}

// The message of the Tool_error that reading `content` throws ("" if it reads).
std::string error_of(const std::string& name, const std::string& content)
{
  try {
    read(name, content);
  } catch(const dm_tool::Tool_error& e) {
    CHECK(e.code == dm_tool::EXIT_INPUT);
    return e.what();
  }
  return "";
}

template <class T>
std::string bytes(T value, bool big_endian = false)
{
  std::string b(sizeof(T), '\0');
  std::memcpy(&b[0], &value, sizeof(T));
  if(big_endian)
    std::reverse(b.begin(), b.end());
  return b;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

const std::string ascii_header = "ply\nformat ascii 1.0\ncomment a tetrahedron\n";

} // namespace

TEST_CASE("ASCII PLY: points bit for bit, polygons, other properties and elements skipped")
{
  const Read r = read("ascii.ply", ascii_header +
                                       "element vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                                       "property float confidence\n"
                                       "element face 4\nproperty list uchar int vertex_indices\nproperty uchar red\n"
                                       "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
                                       "end_header\n"
                                       "0.1 0 0 1\n1 0.30000000000000004 0 1\n0 1 1e-300 1\n-0 0 1 1\n"
                                       "3 0 2 1 255\n3 0 1 3 0\n3 0 3 2 0\n3 1 2 3 0\n"
                                       "0 1\n");
  REQUIRE(r.points.size() == 4);
  CHECK(same_bits(r.points[0].x(), 0.1));
  CHECK(same_bits(r.points[1].y(), 0.30000000000000004));
  CHECK(same_bits(r.points[2].z(), 1e-300));
  CHECK(same_bits(r.points[3].x(), -0.0)); // the sign of zero kept
  REQUIRE(r.polygons.size() == 4);
  CHECK(r.polygons[0] == std::vector<std::size_t>{0, 2, 1});
  CHECK(r.polygons[3] == std::vector<std::size_t>{1, 2, 3});
}

TEST_CASE("ASCII PLY: float coordinates read as float, integer coordinates exactly, vertex_index")
{
  const Read r = read("types.ply", ascii_header +
                                       "element vertex 3\nproperty float x\nproperty int y\nproperty short z\n"
                                       "element face 1\nproperty list uint8 uint32 vertex_index\nend_header\n"
                                       "0.1 16777217 -7\n1 2 3\n4 5 6\n3 2 1 0\n");
  REQUIRE(r.points.size() == 3);
  CHECK(same_bits(r.points[0].x(), double(0.1f)));
  CHECK(same_bits(r.points[0].y(), 16777217.)); // more than a float holds: kept exact
  CHECK(same_bits(r.points[0].z(), -7.));
  REQUIRE(r.polygons.size() == 1);
  CHECK(r.polygons[0] == std::vector<std::size_t>{2, 1, 0});
}

TEST_CASE("binary PLY, little- and big-endian: raw doubles and floats, any index type")
{
  const double x = 0.1, y = -2.5e-310, z = 3.0;
  std::string little = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
                       "property double y\nproperty double z\nelement face 1\n"
                       "property list uchar ushort vertex_indices\nend_header\n";
  for(int i = 0; i < 3; ++i)
    little += bytes(x * (i + 1)) + bytes(y) + bytes(z);
  little += bytes(std::uint8_t(3)) + bytes(std::uint16_t(0)) + bytes(std::uint16_t(1)) + bytes(std::uint16_t(2));
  const Read l = read("little.ply", little);
  REQUIRE(l.points.size() == 3);
  CHECK(same_bits(l.points[2].x(), x * 3));
  CHECK(same_bits(l.points[1].y(), y)); // a subnormal, bit for bit
  REQUIRE(l.polygons.size() == 1);
  CHECK(l.polygons[0] == std::vector<std::size_t>{0, 1, 2});

  std::string big = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 1\n"
                    "property list int int vertex_indices\nend_header\n";
  for(int i = 0; i < 3; ++i)
    big += bytes(float(i) + 0.5f, true) + bytes(0.25f, true) + bytes(-1.f, true);
  big += bytes(std::int32_t(3), true) + bytes(std::int32_t(2), true) + bytes(std::int32_t(0), true) +
         bytes(std::int32_t(1), true);
  const Read b = read("big.ply", big);
  REQUIRE(b.points.size() == 3);
  CHECK(b.points[1].x() == 1.5);
  CHECK(b.points[0].y() == 0.25);
  CHECK(b.points[2].z() == -1.);
  REQUIRE(b.polygons.size() == 1);
  CHECK(b.polygons[0] == std::vector<std::size_t>{2, 0, 1});
}

TEST_CASE("PLY files that crash or exhaust CGAL 5.5.1's reader are input errors")
{
  // fuzz/regressions/crash-cgal-ply-property-before-element.ply: CGAL segfaults.
  CHECK(error_of("property.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 0\nend_header\n")
            .find("malformed PLY header") != std::string::npos);
  // fuzz/regressions/oom-cgal-ply-huge-vertex-count.ply: CGAL pushes points until memory runs out.
  const std::string huge = error_of("huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4888888888\n"
                                                "property float x\nproperty float y\nproperty float z\nend_header\n" +
                                                    bytes(1.f) + bytes(2.f) + bytes(3.f));
  CHECK(!huge.empty());
  // a list whose declared size the rest of the file cannot hold: refused before any allocation
  const std::string list = error_of("list.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                                                "property float y\nproperty float z\nelement face 1\n"
                                                "property list uint int vertex_indices\nend_header\n" +
                                                    bytes(std::uint32_t(4000000000u)));
  CAPTURE(list);
  CHECK(list.find("more than the rest of the file can hold") != std::string::npos);
}

TEST_CASE("PLY content that does not match its header is an input error naming the line")
{
  const std::string header = ascii_header + "element vertex 3\nproperty double x\nproperty double y\n"
                                            "property double z\nelement face 1\n"
                                            "property list uchar int vertex_indices\nend_header\n";
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  CHECK(read("fine.ply", header + vertices + "3 0 1 2\n\n").polygons.size() == 1); // trailing blank lines are fine
  const std::string trailing = error_of("trailing.ply", header + vertices + "3 0 1 2\n3 0 2 1\n");
  CAPTURE(trailing);
  CHECK(trailing.find("trailing content") != std::string::npos);
  CHECK(trailing.find(":15:") != std::string::npos); // the line of the extra face
  CHECK(error_of("range.ply", header + vertices + "3 0 1 3\n").find("uses vertex index 3") != std::string::npos);
  CHECK(error_of("negative.ply", header + vertices + "3 0 -1 2\n").find("negative vertex index") != std::string::npos);
  CHECK(!error_of("missing.ply", header + vertices).empty()); // a face fewer than declared
  CHECK(!error_of("word.ply", header + "0 0 zero\n1 0 0\n0 1 0\n3 0 1 2\n").empty());
  std::string truncated = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\n"
                          "property double y\nproperty double z\nend_header\n" +
                          bytes(1.) + bytes(2.);
  CHECK(!error_of("truncated.ply", truncated).empty());
}
