// A small reader of Python pickles (protocols 2–5): the opcodes that dicts, lists, tuples,
// numbers, strings, bytes and numpy arrays use. Numpy arrays pickle as
// numpy.core.multiarray._reconstruct(ndarray, (0,), b'b') followed by BUILD with the state
// (version, shape, dtype, is_fortran, raw bytes); dtypes as numpy.dtype('f8', False, True)
// + BUILD(byte order); protocol 2 writes bytes as _codecs.encode(text, 'latin1'). Any other
// callable is refused: nothing is ever executed.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace dancenet::motion::pickle {

struct Value;
using Ptr = std::shared_ptr<Value>;

struct Value {
  enum Kind { kNone, kBool, kInt, kFloat, kString, kBytes, kTuple, kList, kDict, kGlobal, kArray, kDtype } kind = kNone;
  int64_t i = 0;        // kBool, kInt
  double f = 0;         // kFloat
  std::string s;        // kString (UTF-8), kBytes, kGlobal ("module.name")
  std::vector<Ptr> items;                        // kTuple, kList
  std::vector<std::pair<Ptr, Ptr>> dict;         // kDict, in insertion order
  // kArray: shape and values (converted to double); kDtype: numpy type code, e.g. "f8".
  std::vector<int64_t> shape;
  std::vector<double> data;
  std::string dtype;
  char byte_order = '<';
  int depth = 1;  // nesting depth, bounded so hostile files cannot exhaust the stack
};

// Parses a whole pickle; throws std::runtime_error "<what>: <problem>" for anything
// malformed, truncated, oversized or unsupported.
Ptr parse(const std::string& bytes, const std::string& what);

// The value stored under a string key of a dict, or nullptr.
Ptr get(const Value& dict, const std::string& key);

}  // namespace dancenet::motion::pickle
