// Base64 for the files the web player embeds, by tinygltf's encoder (Debian's libtinygltf.so
// exports it; its declaration sits inside the header's implementation section, so it is
// repeated here).
#pragma once

#include <string>

namespace tinygltf {
std::string base64_encode(unsigned char const* bytes, unsigned int len);
}

namespace dancenet::exporter {

inline std::string base64(const std::string& bytes) {
  return tinygltf::base64_encode(reinterpret_cast<const unsigned char*>(bytes.data()), unsigned(bytes.size()));
}

}  // namespace dancenet::exporter
