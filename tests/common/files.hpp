// Whole files as strings for tests: read a file's bytes, write bytes to a file.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dancenet::test {

// Every byte of the file at `path`; throws std::runtime_error when it cannot be opened.
inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// Writes `bytes` to `path` exactly (binary, replacing the file) and returns `path`, so a
// test can write and name a file in one expression; throws std::runtime_error on failure.
inline std::string write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
  return path;
}

}  // namespace dancenet::test
