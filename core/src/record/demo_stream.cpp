#include "record/demo_stream.hpp"

#include <cstring>
#include <stdexcept>

namespace hebbsim::demo_stream {

namespace {

constexpr char kError = 'e';

template <class T>
void put_raw(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

void put_text(std::string& out, const std::string& s) {
  put_raw(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}

// Reads from a stream whose every length is checked against what is left of it.
class Reader {
 public:
  explicit Reader(const std::string& bytes)
      : at_(bytes.data()), end_(bytes.data() + bytes.size()) {}
  bool done() const { return at_ == end_; }
  template <class T>
  T raw() {
    T v{};
    need(sizeof v);
    std::memcpy(&v, at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string text(std::uint32_t max) {
    const auto n = raw<std::uint32_t>();
    if (n > max) throw std::runtime_error("a name or text of " + std::to_string(n) + " bytes");
    need(n);
    std::string s(at_, n);
    at_ += n;
    return s;
  }
  void doubles(std::vector<double>& out, std::uint64_t n) {
    if (n > static_cast<std::uint64_t>(end_ - at_) / sizeof(double)) need(SIZE_MAX);
    out.resize(n);
    if (n > 0) std::memcpy(out.data(), at_, n * sizeof(double));
    at_ += n * sizeof(double);
  }

 private:
  void need(std::uint64_t n) const {
    if (n > static_cast<std::uint64_t>(end_ - at_)) throw std::runtime_error("a record cut short");
  }
  const char* at_;
  const char* end_;
};

}  // namespace

void put(std::string& out, const std::string& name, const Value& value) {
  out += static_cast<char>(value.kind);
  put_text(out, name);
  switch (value.kind) {
    case Value::Int:
      put_raw(out, value.i);
      break;
    case Value::Real:
      put_raw(out, value.f);
      break;
    case Value::Text:
    case Value::Refused:
      put_text(out, value.text);
      break;
    case Value::Array:
      put_raw(out, static_cast<std::uint32_t>(value.dims.size()));
      for (std::uint64_t d : value.dims) put_raw(out, d);
      if (!value.data.empty())
        out.append(reinterpret_cast<const char*>(value.data.data()),
                   value.data.size() * sizeof(double));
      break;
  }
}

void put_error(std::string& out, const std::string& message) {
  out += kError;
  put_text(out, message);
}

std::map<std::string, Value> decode(const std::string& bytes, ParseBudget& budget,
                                    std::string& error) {
  constexpr std::uint32_t kMaxName = 4096, kMaxText = 16 << 20;
  std::map<std::string, Value> values;
  Reader in(bytes);
  while (!in.done()) {
    const char kind = in.raw<char>();
    if (kind == kError) {
      error = in.text(kMaxText);
      continue;
    }
    const std::string name = in.text(kMaxName);
    Value v;
    v.kind = static_cast<Value::Kind>(kind);
    switch (kind) {
      case Value::Int:
        v.i = in.raw<long long>();
        break;
      case Value::Real:
        v.f = in.raw<double>();
        break;
      case Value::Text:
      case Value::Refused:
        v.text = in.text(kMaxText);
        break;
      case Value::Array: {
        const auto rank = in.raw<std::uint32_t>();
        if (rank < 1 || rank > 2)
          throw std::runtime_error(name + ": an array of rank " + std::to_string(rank));
        std::uint64_t n = 1;
        for (std::uint32_t k = 0; k < rank; ++k) {
          v.dims.push_back(in.raw<std::uint64_t>());
          if (v.dims.back() != 0 && n > UINT64_MAX / 8 / v.dims.back())
            throw std::runtime_error(name + ": an array too large to hold");
          n *= v.dims.back();
        }
        budget.take(n * sizeof(double), name);
        in.doubles(v.data, n);
        break;
      }
      default:
        throw std::runtime_error("an unknown record (" + std::to_string(kind) + ")");
    }
    budget.take(name.size() + v.text.size() + sizeof(Value), name);
    values[name] = std::move(v);
  }
  return values;
}

}  // namespace hebbsim::demo_stream
