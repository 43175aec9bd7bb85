// The pickle virtual machine, restricted to data: see pickle.hpp.
#include "pickle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

namespace dancenet::motion::pickle {
namespace {

constexpr int kMaxDepth = 200;
constexpr size_t kMaxElements = size_t(1) << 31;

class Machine {
 public:
  Machine(const std::string& b, const std::string& what) : b_(b), what_(what) {}

  Ptr run() {
    for (;;) {
      const uint8_t op = u8();
      switch (op) {
        case 0x80: u8(); break;                 // PROTO
        case 0x95: take(8); break;              // FRAME (length is advisory)
        case '}': push(make(Value::kDict)); break;
        case ']': push(make(Value::kList)); break;
        case ')': push(make(Value::kTuple)); break;
        case '(': marks_.push_back(stack_.size()); break;
        case 'N': push(make(Value::kNone)); break;
        case 0x88: case 0x89: { auto v = make(Value::kBool); v->i = op == 0x88; push(v); break; }
        case 'K': push_int(u8()); break;
        case 'M': push_int(le(2)); break;
        case 'J': push_int(static_cast<int32_t>(le(4))); break;
        case 0x8a: {  // LONG1: little-endian two's complement
          const size_t n = u8();
          if (n > 8) fail("integer too large");
          const std::string d = take(n);
          int64_t v = 0;
          for (size_t k = 0; k < n; ++k) v |= int64_t(uint8_t(d[k])) << (8 * k);
          if (n > 0 && n < 8 && (uint8_t(d[n - 1]) & 0x80)) v -= int64_t(1) << (8 * n);
          push_int(v);
          break;
        }
        case 'G': {
          const std::string d = take(8);
          uint64_t u = 0;
          for (int k = 0; k < 8; ++k) u = (u << 8) | uint8_t(d[k]);
          auto v = make(Value::kFloat);
          std::memcpy(&v->f, &u, 8);
          push(v);
          break;
        }
        case 'X': push_text(Value::kString, le(4)); break;
        case 0x8c: push_text(Value::kString, u8()); break;
        case 0x8d: push_text(Value::kString, le(8)); break;
        case 'T': push_text(Value::kBytes, le(4)); break;
        case 'U': push_text(Value::kBytes, u8()); break;
        case 'B': push_text(Value::kBytes, le(4)); break;
        case 'C': push_text(Value::kBytes, u8()); break;
        case 0x8e:  // BINBYTES8
        case 0x96:  // BYTEARRAY8 (protocol 5 numpy data)
          push_text(Value::kBytes, le(8));
          break;
        case 0x97: case 0x98: fail("out-of-band buffers (pickled with a buffer_callback) are not in the file");
        case 'q': memo_[u8()] = top(); break;
        case 'r': memo_[le(4)] = top(); break;
        case 0x94: memo_[memo_.size()] = top(); break;
        case 'h': push(memo(u8())); break;
        case 'j': push(memo(le(4))); break;
        case 'c': {
          auto v = make(Value::kGlobal);
          const std::string module = line();  // two statements: operands of + are unsequenced
          v->s = module + "." + line();
          push(v);
          break;
        }
        case 0x93: {
          Ptr name = pop(), module = pop();
          if (module->kind != Value::kString || name->kind != Value::kString) fail("bad STACK_GLOBAL");
          auto v = make(Value::kGlobal);
          v->s = module->s + "." + name->s;
          push(v);
          break;
        }
        case 0x85: tuple_of(1); break;
        case 0x86: tuple_of(2); break;
        case 0x87: tuple_of(3); break;
        case 't': {
          auto v = make(Value::kTuple);
          v->items = pop_to_mark();
          push(nest(v));
          break;
        }
        case 'R': { Ptr args = pop(), f = pop(); push(reduce(f, args)); break; }
        case 'b': { Ptr state = pop(); build(top(), state); break; }
        case 's': {
          Ptr v = pop(), k = pop();
          Ptr d = top();
          if (d->kind != Value::kDict) fail("SETITEM on a non-dict");
          d->dict.emplace_back(k, v);
          nest_into(d, {k, v});
          break;
        }
        case 'u': {
          auto kv = pop_to_mark();
          Ptr d = top();
          if (d->kind != Value::kDict || kv.size() % 2) fail("bad SETITEMS");
          for (size_t k = 0; k < kv.size(); k += 2) d->dict.emplace_back(kv[k], kv[k + 1]);
          nest_into(d, kv);
          break;
        }
        case 'a': {
          Ptr v = pop();
          Ptr l = top();
          if (l->kind != Value::kList) fail("APPEND on a non-list");
          l->items.push_back(v);
          nest_into(l, {v});
          break;
        }
        case 'e': {
          auto vs = pop_to_mark();
          Ptr l = top();
          if (l->kind != Value::kList) fail("APPENDS on a non-list");
          l->items.insert(l->items.end(), vs.begin(), vs.end());
          nest_into(l, vs);
          break;
        }
        case '.': {
          Ptr r = pop();
          return r;
        }
        default: {
          char buf[64];
          std::snprintf(buf, sizeof buf, "unsupported pickle opcode 0x%02x at byte %zu", op, pos_ - 1);
          fail(buf);
        }
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw std::runtime_error(what_ + ": " + why); }

  uint8_t u8() {
    if (pos_ >= b_.size()) fail("truncated pickle");
    return uint8_t(b_[pos_++]);
  }
  uint64_t le(int n) {
    const std::string d = take(n);
    uint64_t v = 0;
    for (int k = n - 1; k >= 0; --k) v = (v << 8) | uint8_t(d[k]);
    return v;
  }
  std::string take(uint64_t n) {
    if (n > b_.size() - pos_) fail("truncated pickle (a " + std::to_string(n) + "-byte field runs past the end)");
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::string line() {
    const size_t e = b_.find('\n', pos_);
    if (e == std::string::npos || e - pos_ > 256) fail("bad GLOBAL name");
    std::string s = b_.substr(pos_, e - pos_);
    pos_ = e + 1;
    return s;
  }

  static Ptr make(Value::Kind k) {
    auto v = std::make_shared<Value>();
    v->kind = k;
    return v;
  }
  void push(Ptr v) {
    if (stack_.size() > 1'000'000) fail("pickle stack too deep");
    stack_.push_back(std::move(v));
  }
  Ptr pop() {
    if (stack_.empty() || (!marks_.empty() && stack_.size() <= marks_.back())) fail("pickle stack underflow");
    Ptr v = stack_.back();
    stack_.pop_back();
    return v;
  }
  Ptr top() {
    if (stack_.empty()) fail("pickle stack underflow");
    return stack_.back();
  }
  std::vector<Ptr> pop_to_mark() {
    if (marks_.empty()) fail("missing MARK");
    const size_t m = marks_.back();
    marks_.pop_back();
    std::vector<Ptr> v(stack_.begin() + m, stack_.end());
    stack_.resize(m);
    return v;
  }
  Ptr memo(uint64_t k) {
    auto it = memo_.find(k);
    if (it == memo_.end()) fail("reference to an unknown memo entry " + std::to_string(k));
    return it->second;
  }
  void push_int(int64_t x) {
    auto v = make(Value::kInt);
    v->i = x;
    push(v);
  }
  void push_text(Value::Kind k, uint64_t n) {
    auto v = make(k);
    v->s = take(n);
    push(v);
  }
  // Containers record how deep they nest; a hostile file cannot build an unbounded chain.
  void nest_into(const Ptr& c, const std::vector<Ptr>& kids) {
    for (const auto& k : kids) c->depth = std::max(c->depth, k->depth + 1);
    if (c->depth > kMaxDepth) fail("pickle nests too deeply");
  }
  void nest_into(const Ptr& c, std::initializer_list<Ptr> kids) { nest_into(c, std::vector<Ptr>(kids)); }
  Ptr nest(const Ptr& c) {
    nest_into(c, c->items);
    return c;
  }
  void tuple_of(int n) {
    auto v = make(Value::kTuple);
    v->items.resize(n);
    for (int k = n - 1; k >= 0; --k) v->items[k] = pop();
    push(nest(v));
  }

  Ptr reduce(const Ptr& f, const Ptr& args) {
    if (f->kind != Value::kGlobal || args->kind != Value::kTuple) fail("REDUCE of a non-callable");
    const std::string& g = f->s;
    if (g == "numpy.core.multiarray._reconstruct" || g == "numpy._core.multiarray._reconstruct") return make(Value::kArray);
    if (g == "numpy.dtype") {
      if (args->items.empty() || args->items[0]->kind != Value::kString) fail("bad numpy.dtype arguments");
      auto d = make(Value::kDtype);
      d->dtype = args->items[0]->s;
      return d;
    }
    if (g == "_codecs.encode") {  // protocol 2's bytes: latin-1 text
      if (args->items.size() != 2 || args->items[0]->kind != Value::kString) fail("bad _codecs.encode arguments");
      auto v = make(Value::kBytes);
      const std::string& u = args->items[0]->s;
      for (size_t k = 0; k < u.size(); ++k) {
        const uint8_t c = uint8_t(u[k]);
        if (c < 0x80) {
          v->s.push_back(char(c));
        } else if ((c & 0xe0) == 0xc0 && k + 1 < u.size()) {
          v->s.push_back(char(((c & 0x1f) << 6) | (uint8_t(u[++k]) & 0x3f)));
        } else {
          fail("bytes text is not latin-1");
        }
      }
      return v;
    }
    if (g == "numpy.core.numeric._frombuffer" || g == "numpy._core.numeric._frombuffer") {  // protocol 5
      const auto& a = args->items;
      if (a.size() != 4 || a[0]->kind != Value::kBytes || a[1]->kind != Value::kDtype || a[2]->kind != Value::kTuple ||
          a[3]->kind != Value::kString)
        fail("bad numpy _frombuffer arguments");
      auto v = make(Value::kArray);
      fill(*v, *a[1], shape_of(*a[2]), a[0]->s, a[3]->s == "F");
      return v;
    }
    if (g == "numpy.core.multiarray.scalar" || g == "numpy._core.multiarray.scalar") {
      if (args->items.size() != 2 || args->items[0]->kind != Value::kDtype || args->items[1]->kind != Value::kBytes)
        fail("bad numpy scalar");
      auto a = make(Value::kArray);
      fill(*a, *args->items[0], {}, args->items[1]->s, false);
      return a;
    }
    fail("refusing to call '" + g.substr(0, 80) + "' (not numpy array data)");
  }

  void build(const Ptr& obj, const Ptr& state) {
    if (obj->kind == Value::kDtype) {
      if (state->kind == Value::kTuple && state->items.size() >= 2 && state->items[1]->kind == Value::kString &&
          state->items[1]->s.size() == 1)
        obj->byte_order = state->items[1]->s[0];
      return;
    }
    if (obj->kind != Value::kArray || state->kind != Value::kTuple || state->items.size() != 5)
      fail("unsupported BUILD (only numpy arrays and dtypes)");
    const auto& st = state->items;
    if (st[1]->kind != Value::kTuple || st[2]->kind != Value::kDtype || st[4]->kind != Value::kBytes)
      fail("bad numpy array state");
    fill(*obj, *st[2], shape_of(*st[1]), st[4]->s, st[3]->kind == Value::kBool && st[3]->i);
  }

  std::vector<int64_t> shape_of(const Value& tuple) {
    std::vector<int64_t> shape;
    for (const auto& d : tuple.items) {
      if (d->kind != Value::kInt || d->i < 0) fail("bad numpy array shape");
      shape.push_back(d->i);
    }
    return shape;
  }

  void fill(Value& a, const Value& dtype, std::vector<int64_t> shape, const std::string& raw, bool fortran) {
    const std::string& t = dtype.dtype;
    if (t.size() < 2) fail("unsupported numpy dtype '" + t + "'");
    const char kind = t[0];
    const int size = std::atoi(t.c_str() + 1);
    if (!((kind == 'f' && (size == 4 || size == 8)) || ((kind == 'i' || kind == 'u') && (size == 1 || size == 2 || size == 4 || size == 8))))
      fail("unsupported numpy dtype '" + t.substr(0, 10) + "'");
    size_t n = 1;
    for (int64_t d : shape) {
      if (d > 0 && n > kMaxElements / size_t(d)) fail("absurd numpy array size");
      n *= size_t(d);
    }
    if (raw.size() != n * size)
      fail("numpy array data has " + std::to_string(raw.size()) + " bytes, its shape needs " + std::to_string(n * size));
    const bool swap = dtype.byte_order == '>';
    const size_t bytes = size == 1 ? 1 : size == 2 ? 2 : size == 4 ? 4 : 8;  // ≤ 8, visibly to the compiler
    std::vector<double> v(n);
    for (size_t k = 0; k < n; ++k) {
      unsigned char buf[8];
      std::memcpy(buf, raw.data() + k * bytes, bytes);
      if (swap)  // big-endian (a loop: GCC 12 warns falsely about a vectorised std::reverse here)
        for (size_t a = 0, b = bytes - 1; a < b; ++a, --b) std::swap(buf[a], buf[b]);
      if (kind == 'f') {
        if (size == 4) { float x; std::memcpy(&x, buf, 4); v[k] = x; }
        else { double x; std::memcpy(&x, buf, 8); v[k] = x; }
      } else {
        uint64_t u = 0;
        for (int b = size - 1; b >= 0; --b) u = (u << 8) | buf[b];
        int64_t s = int64_t(u);
        if (kind == 'i' && size < 8 && (u >> (8 * size - 1)) & 1) s -= int64_t(1) << (8 * size);
        v[k] = kind == 'u' ? double(u) : double(s);
      }
    }
    if (fortran && shape.size() > 1) {  // to row-major
      std::vector<double> c(n);
      std::vector<int64_t> idx(shape.size(), 0);
      for (size_t k = 0; k < n; ++k) {
        size_t f = 0, stride = 1;
        for (size_t d = 0; d < shape.size(); ++d) f += idx[d] * stride, stride *= shape[d];
        c[k] = v[f];
        for (int d = int(shape.size()) - 1; d >= 0 && ++idx[d] == shape[d]; --d) idx[d] = 0;
      }
      v.swap(c);
    }
    a.shape = std::move(shape);
    a.data = std::move(v);
    a.dtype = t;
  }

  const std::string& b_;
  const std::string& what_;
  size_t pos_ = 0;
  std::vector<Ptr> stack_;
  std::vector<size_t> marks_;
  std::unordered_map<uint64_t, Ptr> memo_;
};

}  // namespace

Ptr parse(const std::string& bytes, const std::string& what) {
  if (bytes.empty()) throw std::runtime_error(what + ": empty file");
  Machine m(bytes, what);
  return m.run();
}

Ptr get(const Value& d, const std::string& key) {
  for (const auto& [k, v] : d.dict)
    if (k->kind == Value::kString && k->s == key) return v;
  return nullptr;
}

}  // namespace dancenet::motion::pickle
