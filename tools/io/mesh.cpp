// The mesh reader: the bytes are checked (mesh_records.cpp), read by CGAL into a polygon soup
// (mesh_read.cpp), the soup checked and triangulated (mesh_soup.cpp), the surface checked
// (mesh_surface.cpp) and measured (mesh_measure.cpp). This file holds the stages' order, the file
// and its format; it includes no CGAL.
#include "mesh.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <new>
#include <sstream>
#include <string>

#include "mesh_detail.h"

namespace pqh::io {
namespace {

bool is_blank(std::string_view bytes) {
  return std::all_of(bytes.begin(), bytes.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

}  // namespace

namespace detail {

std::string number(double value) {
  std::ostringstream out;
  out.precision(7);
  out << value;
  return out.str();
}

}  // namespace detail

std::string_view to_string(MeshFormat format) {
  switch (format) {
    case MeshFormat::off: return "off";
    case MeshFormat::obj: return "obj";
    case MeshFormat::stl: return "stl";
    case MeshFormat::ply: return "ply";
  }
  return "?";
}

bool mesh_format_of(std::string_view path, MeshFormat& format) {
  const std::size_t dot = path.rfind('.');
  if (dot == std::string_view::npos) return false;
  std::string extension(path.substr(dot + 1));
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension == "off") format = MeshFormat::off;
  else if (extension == "obj") format = MeshFormat::obj;
  else if (extension == "stl") format = MeshFormat::stl;
  else if (extension == "ply") format = MeshFormat::ply;
  else return false;
  return true;
}

MeshFile read_mesh(std::string_view bytes, MeshFormat format, const MeshLimits& limits) {
  MeshFile file;
  if (static_cast<std::int64_t>(bytes.size()) > limits.max_bytes) {
    file.outcome = Outcome::invalid("the file has " + std::to_string(bytes.size()) + " bytes, more than the limit of " +
                                    std::to_string(limits.max_bytes));
    return file;
  }
  if (is_blank(bytes)) {
    file.outcome = Outcome::invalid("empty: the file holds no data");
    return file;
  }
  try {
    Outcome header = Outcome::success();
    if (format == MeshFormat::off) header = detail::check_off(bytes, limits);
    if (format == MeshFormat::obj) header = detail::check_obj(bytes);
    if (format == MeshFormat::ply) header = detail::check_ply(bytes);
    if (!header.is_ok()) {
      file.outcome = header;
      return file;
    }
    detail::Soup soup;
    file.outcome = detail::read_soup(bytes, format, limits, soup);
    if (!file.outcome.is_ok()) return file;
    file.outcome = detail::check_soup(soup, file.mesh.notes);
    if (!file.outcome.is_ok()) return file;
    file.outcome = detail::check_surface(soup, limits, file.mesh);
  } catch (const std::bad_alloc&) {
    file.outcome = Outcome::invalid("out of memory while reading the mesh");
  } catch (const std::exception& e) {
    file.outcome = Outcome::invalid(std::string("the mesh could not be processed: ") + e.what());
  }
  if (!file.outcome.is_ok()) file.mesh = Mesh{};
  return file;
}

MeshFile read_mesh_file(const std::string& path, const MeshLimits& limits) {
  MeshFile file;
  MeshFormat format{};
  if (!mesh_format_of(path, format)) {
    file.outcome = Outcome::invalid("unknown mesh format: the extension must be .off, .obj, .stl or .ply");
    return file;
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    file.outcome = Outcome::invalid("cannot open file");
    return file;
  }
  stream.seekg(0, std::ios::end);
  const std::streamoff size = stream.tellg();
  if (size < 0) {
    file.outcome = Outcome::invalid("cannot read file");
    return file;
  }
  if (size > limits.max_bytes) {
    file.outcome = Outcome::invalid("the file has " + std::to_string(size) + " bytes, more than the limit of " +
                                    std::to_string(limits.max_bytes));
    return file;
  }
  stream.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!stream.read(bytes.data(), size)) {
    file.outcome = Outcome::invalid("cannot read file");
    return file;
  }
  return read_mesh(bytes, format, limits);
}

}  // namespace pqh::io
