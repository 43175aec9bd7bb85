// safetensors: round trip, the PyTorch reference's files, clear errors on malformed files,
// and a bounded random-mutation fuzz of the reader.
#include "dancenet/core/rng.hpp"
#include "dancenet/core/safetensors.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

namespace dancenet::core {
namespace {

std::vector<uint8_t> file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(f), {});
}

std::string parse_error(const std::vector<uint8_t>& bytes) {
  try {
    parse_safetensors(bytes.data(), bytes.size(), "test.safetensors");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// A file with the given raw header text (padded) and `data_bytes` zero bytes of data.
std::vector<uint8_t> with_header(std::string h, size_t data_bytes) {
  h.append((8 - h.size() % 8) % 8, ' ');
  std::vector<uint8_t> b(8 + h.size() + data_bytes, 0);
  const uint64_t n = h.size();
  std::memcpy(b.data(), &n, 8);
  std::memcpy(b.data() + 8, h.data(), h.size());
  return b;
}

TEST(Safetensors, RoundTripsWithMetadataAndLayout) {
  Rng rng(5);
  std::map<std::string, Tensor> t = {{"b.weight", rng.normal({3, 4})},
                                     {"a.bias", rng.normal({4})},
                                     {"scalar", Tensor::scalar(2.5f)},
                                     {"four.d", rng.normal({2, 1, 3, 2})},
                                     {"empty", Tensor::zeros({0, 3})}};
  const test::TempDir tmp;
  const std::string path = tmp.file("roundtrip.safetensors");
  write_safetensors(path, t, {{"config", R"({"d_model": 256})"}, {"format", "dancenet-1"}});
  SafeTensors r = read_safetensors(path);
  EXPECT_EQ(r.metadata.at("format"), "dancenet-1");
  EXPECT_EQ(nlohmann::json::parse(r.metadata.at("config"))["d_model"], 256);
  ASSERT_EQ(r.tensors.size(), t.size());
  for (auto& [name, v] : t) {
    EXPECT_EQ(r.tensors.at(name).shape(), v.shape()) << name;
    EXPECT_EQ(r.tensors.at(name).to_vector(), v.to_vector()) << name;
  }
  // Layout: 8 + n is a multiple of 8, tensors back to back in sorted-name order.
  std::vector<uint8_t> bytes = file_bytes(path);
  uint64_t n;
  std::memcpy(&n, bytes.data(), 8);
  EXPECT_EQ((8 + n) % 8, 0u);
  auto header = nlohmann::json::parse(bytes.begin() + 8, bytes.begin() + 8 + n);
  EXPECT_EQ(header["a.bias"]["data_offsets"], nlohmann::json::array({0, 16}));
  EXPECT_EQ(header["b.weight"]["data_offsets"], nlohmann::json::array({16, 64}));
  EXPECT_EQ(bytes.size(), 8 + n + 4 * (4 + 12 + 0 + 12 + 1));
}

TEST(Safetensors, ReadsTheReferenceExports) {
  const std::string dir = DANCENET_TEST_DATA "/model/tiny-s1/";  // the reference's export, as is
  SafeTensors w = read_safetensors(dir + "weights.safetensors");
  EXPECT_EQ(w.metadata.at("format"), "dancenet-ref-1");
  EXPECT_EQ(nlohmann::json::parse(w.metadata.at("config"))["joints"], 24);
  EXPECT_EQ(w.tensors.size(), 78u);
  EXPECT_EQ(w.tensors.at("s1.decoder.embed.blocks.0.fk.weight").shape(), (Shape{24, 8, 8}));
  SafeTensors in = read_safetensors(dir + "inputs.safetensors");
  EXPECT_EQ(in.tensors.at("dec_in").shape(), (Shape{2, 12, 24, 7}));
  SafeTensors out = read_safetensors(dir + "outputs.safetensors");
  EXPECT_EQ(out.tensors.size(), 187u);
  // Rewriting reproduces the reference's data section byte for byte (same order, offsets).
  const test::TempDir tmp;
  const std::string path = tmp.file("rewrite.safetensors");
  write_safetensors(path, w.tensors, w.metadata);
  std::vector<uint8_t> a = file_bytes(dir + "weights.safetensors"), b = file_bytes(path);
  uint64_t na, nb;
  std::memcpy(&na, a.data(), 8);
  std::memcpy(&nb, b.data(), 8);
  ASSERT_EQ(a.size() - na, b.size() - nb);
  EXPECT_TRUE(std::equal(a.begin() + 8 + na, a.end(), b.begin() + 8 + nb));
}

TEST(Safetensors, MalformedFilesGiveClearErrors) {
  EXPECT_NE(parse_error({1, 2, 3}).find("need at least 8"), std::string::npos);
  std::vector<uint8_t> big(16, 0);
  big[5] = 1;  // header length 2^40
  EXPECT_NE(parse_error(big).find("implausibly large"), std::string::npos);
  std::vector<uint8_t> trunc = with_header(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", 8);
  trunc.resize(20);
  EXPECT_NE(parse_error(trunc).find("truncated"), std::string::npos);
  EXPECT_NE(parse_error(with_header("{\"a\": [", 0)).find("not valid JSON"), std::string::npos);
  EXPECT_NE(parse_error(with_header("[1, 2]", 0)).find("not a JSON object"), std::string::npos);
  EXPECT_NE(parse_error(with_header(R"({"a":{"dtype":"F16","shape":[2],"data_offsets":[0,4]}})", 4))
                .find("dtype F16, only F32"),
            std::string::npos);
  EXPECT_NE(
      parse_error(with_header(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", 4)).find("out of range"),
      std::string::npos);
  EXPECT_NE(
      parse_error(with_header(R"({"a":{"dtype":"F32","shape":[3],"data_offsets":[0,8]}})", 8)).find("needs 12 bytes"),
      std::string::npos);
  EXPECT_NE(parse_error(with_header(R"({"a":{"dtype":"F32","shape":[1,1,1,1,1],"data_offsets":[0,4]}})", 4))
                .find("at most 4"),
            std::string::npos);
  EXPECT_NE(
      parse_error(with_header(R"({"a":{"dtype":"F32","shape":[-1],"data_offsets":[0,4]}})", 4)).find("non-negative"),
      std::string::npos);
  EXPECT_NE(parse_error(with_header(R"({"a":{"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,0]}})", 0))
                .find("larger than"),
            std::string::npos);
  EXPECT_NE(parse_error(with_header(R"({"__metadata__":{"k":3}})", 0)).find("not a string"), std::string::npos);
  try {
    read_safetensors("/nonexistent/x.safetensors");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.safetensors: cannot open"), std::string::npos);
  }
}

TEST(Safetensors, FuzzedFilesNeverCrash) {
  Rng rng(99);
  std::map<std::string, Tensor> t = {{"w", rng.normal({3, 4})}, {"b", rng.normal({4})}, {"s", Tensor::scalar(1)}};
  const test::TempDir tmp;
  const std::string path = tmp.file("fuzz.safetensors");
  write_safetensors(path, t, {{"config", "{\"x\": 1}"}});
  const std::vector<uint8_t> good = file_bytes(path);
  int accepted = 0, rejected = 0;
  for (int iter = 0; iter < 4000; ++iter) {
    std::vector<uint8_t> b = good;
    const int kind = static_cast<int>(rng.randint(4));
    const int edits = 1 + static_cast<int>(rng.randint(4));
    for (int e = 0; e < edits; ++e) {
      if (kind == 0) {  // flip bytes anywhere (mostly the header: it is most of the file)
        b[rng.randint(static_cast<int64_t>(b.size()))] ^= static_cast<uint8_t>(1 + rng.randint(255));
      } else if (kind == 1) {  // truncate
        b.resize(rng.randint(static_cast<int64_t>(b.size()) + 1));
      } else if (kind == 2 && b.size() >= 8) {  // overwrite one header-length byte
        b[rng.randint(8)] = static_cast<uint8_t>(rng.randint(256));
      } else if (b.size() > 8) {  // replace a header character with a JSON-significant one
        const char specials[] = "{}[]\":,0123456789-e.";
        b[8 + rng.randint(static_cast<int64_t>(b.size()) - 8)] =
            static_cast<uint8_t>(specials[rng.randint(sizeof(specials) - 1)]);
      }
    }
    try {
      SafeTensors r = parse_safetensors(b.data(), b.size(), "fuzz");
      ++accepted;
      for (auto& [name, v] : r.tensors) ASSERT_GE(v.numel(), 0);
    } catch (const std::runtime_error& e) {
      ++rejected;
      EXPECT_EQ(std::string(e.what()).rfind("fuzz: ", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(rejected, 1000);
  EXPECT_GT(accepted, 0);  // e.g. flipped data bytes still parse
}

}  // namespace
}  // namespace dancenet::core
